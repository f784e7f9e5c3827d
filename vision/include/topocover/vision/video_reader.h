// Reads a video file's frames as 8-bit grey (luma), straight from the decoder's
// luma plane through libavcodec: the tracker needs brightness only, so the colour
// conversion that cv::VideoCapture does on every frame (YUV to BGR, then BGR back
// to grey) is skipped. Limited-range ("TV", 16 to 235) luma is stretched to full
// range, so the frames equal cv::cvtColor(BGR2GRAY) of the colour frames to within
// rounding and match a background image taken from the same camera. Pixel formats
// without a luma plane (RGB, palettes, packed YUV) go through swscale to grey.
// Streaming: one decoded frame is kept at a time.
#pragma once

#include "topocover/core/error.h"

#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace topocover {

class VideoReader {
 public:
  // Any file FFmpeg demuxes and decodes (its best video stream).
  static Result<VideoReader> Open(const std::string& path);

  VideoReader(VideoReader&&) noexcept;
  VideoReader& operator=(VideoReader&&) noexcept;
  ~VideoReader();

  // The next frame as CV_8UC1 (valid until the next call); false at the end of the
  // stream or when the file cannot be read further (then `damage()` says why).
  bool Read(cv::Mat* grey);
  // Seconds from the stream's start of the frame last read (its presentation time),
  // or the frame's index over the frame rate when the container has no time.
  double time_s() const;
  double fps() const;
  // Frames in the stream as the container states it (or from its duration); 0 when
  // unknown.
  long long frame_count() const;
  int width() const;
  int height() const;
  // Why reading stopped before the end of the stream (empty at a clean end).
  const std::string& damage() const;

 private:
  struct State;
  explicit VideoReader(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

}  // namespace topocover
