// The tracking pass's frames decoded ahead on a thread of their own: while the
// tracker works on one frame, the decoder (and the stretch to full range, and the
// chroma where they are wanted) works on the next ones, so the pass runs at about
// the slower of the two rather than their sum. Where the decoder keeps more than one
// core busy by itself (MPEG-4, H.264), another thread would only compete with it:
// the frames are then read on the caller's thread. Either way they come out in
// order, the same as read directly.
#pragma once

#include "frame_source.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

namespace topocover {

// One frame as read: its grey in the source's range, its time, and where asked for
// its grey in full range and its chroma planes (full range; when the frame has
// them).
struct DecodedFrame {
  cv::Mat grey;       // in the source's range (FrameSource::range())
  cv::Mat grey_full;  // empty: not asked for; the same pixels as grey in full range
  cv::Mat cb, cr;     // empty: not asked for, or none
  double t_s = 0;
};

// What FramePrefetch hands on besides each frame's grey in the source's range.
struct FrameParts {
  bool full_range = false;  // grey_full (the whole frame stretched where limited)
  bool chroma = false;      // cb, cr
};

class FramePrefetch {
 public:
  // Takes over `source`. With `current` (a frame just read from it, not yet
  // handed on), that frame comes first. At most `depth` frames wait decoded. No
  // thread when the source decodes on many threads itself.
  FramePrefetch(FrameSource source, FrameParts parts, const cv::Mat* current = nullptr,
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
  // The frame just read as `grey`, copied when it must outlive the next read.
  DecodedFrame Take(const cv::Mat& grey, long long index, bool copy);
  // Reads the source's next frame into `frame`; false at its end, with `why` the
  // reason it stopped early (empty at a clean end).
  bool ReadNext(DecodedFrame* frame, bool copy, std::string* why);
  // The decoder thread.
  void Run();

  FrameSource source_;  // the decoder thread's alone while it runs
  const FrameParts parts_;
  const std::size_t depth_;
  const LumaRange range_;
  const long long total_;
  long long next_index_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<DecodedFrame> ready_;
  bool threaded_ = false;  // a decoder thread runs
  bool done_ = false;      // the source is at its end (or failed)
  bool stop_ = false;      // the reader wants no more
  std::string damage_;
  std::thread thread_;
};

}  // namespace topocover
