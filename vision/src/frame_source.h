// Frames of a video file or an image sequence, as 8-bit grey, with their times and
// colour: what the tracking pass reads (track_video.cc), directly or through
// FramePrefetch (frame_prefetch.h).
#pragma once

#include "topocover/core/error.h"
#include "topocover/vision/video_reader.h"

#include <glob.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace topocover {

// The chroma planes (Cb, Cr) of a BGR image; false for an empty one.
inline bool ChromaOfImage(const cv::Mat& bgr, cv::Mat* cb, cv::Mat* cr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return false;
  cv::Mat ycrcb, planes[3];
  cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
  cv::split(ycrcb, planes);
  *cr = planes[1];
  *cb = planes[2];
  return true;
}

// Frames, as 8-bit grey, from a video file or an image sequence.
class FrameSource {
 public:
  static Result<FrameSource> Open(const std::string& path, double sequence_fps) {
    FrameSource s;
    if (path.find('*') != std::string::npos) {
      glob_t g{};
      if (glob(path.c_str(), 0, nullptr, &g) == 0) {
        for (std::size_t k = 0; k < g.gl_pathc; ++k) s.files_.emplace_back(g.gl_pathv[k]);
      }
      globfree(&g);
      std::sort(s.files_.begin(), s.files_.end());
      if (s.files_.empty()) return Error{"no image matches the pattern", path};
      s.fps_ = sequence_fps;
      s.total_ = static_cast<long long>(s.files_.size());
      return s;
    }
    Result<VideoReader> video = VideoReader::Open(path);
    if (!video) return video.error();
    s.fps_ = video->fps();
    if (!(s.fps_ > 0 && s.fps_ < 10000)) s.fps_ = sequence_fps;
    s.total_ = video->frame_count();
    s.video_.emplace(std::move(*video));
    return s;
  }
  // Past the next frame, decoding it only where it must (video_reader.h).
  bool Skip() {
    if (video_) return video_->Skip();
    if (next_ >= files_.size()) return false;
    ++next_;
    return true;
  }
  // The next frame (valid until the next call), grey in range().
  bool Read(cv::Mat* frame) {
    if (video_) return video_->Read(frame);
    if (next_ >= files_.size()) return false;
    *frame = cv::imread(files_[next_++], cv::IMREAD_GRAYSCALE);
    return !frame->empty();
  }
  // The chroma planes (Cb, Cr) of the frame last read in full range (valid until the
  // next read); false when it has none. An image sequence's frame is read again in
  // colour for them.
  bool Chroma(cv::Mat* cb, cv::Mat* cr) {
    if (video_) {
      if (!video_->Chroma(cb, cr)) return false;
      if (range() == LumaRange::kLimited) {
        StretchChromaToFullRange(*cb, &cb_);
        StretchChromaToFullRange(*cr, &cr_);
        *cb = cb_;
        *cr = cr_;
      }
      return true;
    }
    if (next_ == 0) return false;
    if (!ChromaOfImage(cv::imread(files_[next_ - 1], cv::IMREAD_COLOR), &cb_, &cr_))
      return false;
    *cb = cb_;
    *cr = cr_;
    return true;
  }
  LumaRange range() const { return video_ ? video_->range() : LumaRange::kFull; }
  // The frame last read in full range: stretched, or the frame itself (valid until
  // the next read).
  cv::Mat FullRange(const cv::Mat& frame) const {
    if (range() == LumaRange::kFull) return frame;
    cv::Mat full;
    StretchToFullRange(frame, &full);
    return full;
  }
  double fps() const { return fps_; }
  // The time of the frame last read, from the container when it says, else from
  // the frame rate.
  double TimeOf(long long index) const {
    return video_ ? video_->time_s() : index / fps_;
  }
  long long total() const { return total_ > 0 ? total_ : 0; }
  // Whether decoding keeps more than one core busy by itself.
  bool DecodesOnManyThreads() const { return video_ && video_->DecodesOnManyThreads(); }
  // Why the video stopped early, if it did.
  std::string damage() const { return video_ ? video_->damage() : std::string(); }

 private:
  std::vector<std::string> files_;
  std::size_t next_ = 0;
  std::optional<VideoReader> video_;
  cv::Mat cb_, cr_;
  double fps_ = 0;
  long long total_ = 0;
};

}  // namespace topocover
