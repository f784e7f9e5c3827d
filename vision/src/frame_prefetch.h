// The tracking pass's frames decoded ahead on a thread of their own: while the
// tracker works on one frame, the decoder (and the stretch to full range, and the
// chroma where they are wanted) works on the next ones, so the pass runs at about
// the slower of the two rather than their sum. The frames come out in order, the
// same as read directly.
#pragma once

#include "frame_source.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

namespace topocover {

// One frame as read: its grey in the source's range, in full range, its time, and
// its chroma planes (full range) when asked for and the frame has them.
struct DecodedFrame {
  cv::Mat grey;       // in the source's range (FrameSource::range())
  cv::Mat grey_full;  // in full range (the same pixels when the range is full)
  cv::Mat cb, cr;     // empty: not asked for, or none
  double t_s = 0;
};

class FramePrefetch {
 public:
  // Takes over `source`. With `current` (a frame just read from it, not yet
  // handed on), that frame comes first. At most `depth` frames wait decoded.
  FramePrefetch(FrameSource source, bool chroma, const cv::Mat* current = nullptr,
                int depth = 8);
  ~FramePrefetch();  // stops the decoder and waits for it
  FramePrefetch(const FramePrefetch&) = delete;
  FramePrefetch& operator=(const FramePrefetch&) = delete;

  // The next frame; false at the end of the source (see damage()).
  bool Next(DecodedFrame* frame);

  LumaRange range() const { return range_; }
  long long total() const { return total_; }
  // Why the source stopped early, if it did (known once Next has returned false).
  std::string damage() const;

 private:
  DecodedFrame Take(const cv::Mat& grey, long long index);
  void Run();

  FrameSource source_;  // the decoder thread's alone while it runs
  const bool chroma_;
  const std::size_t depth_;
  const LumaRange range_;
  const long long total_;
  long long next_index_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<DecodedFrame> ready_;
  bool done_ = false;  // the source is at its end (or failed)
  bool stop_ = false;  // the reader wants no more
  std::string damage_;
  std::thread thread_;
};

}  // namespace topocover
