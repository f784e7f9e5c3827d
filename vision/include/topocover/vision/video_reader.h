// Reads a video file's frames as 8-bit luma, straight from the decoder's luma
// plane through libavcodec: the tracker needs brightness only, so the colour
// conversion that cv::VideoCapture does on every frame (YUV to BGR, then BGR back
// to grey) is skipped. Most cameras' video is limited-range ("TV", luma 16 to 235):
// the reader says so per frame and leaves the stretch to full range to the reader's
// user, who may need only a part of the frame (StretchToFullRange); stretched, the
// frames equal the grey of what was encoded to within rounding, and so match a
// background image taken from the same camera. Pixel formats without a luma plane
// (RGB, palettes, packed YUV) go through swscale to full-range YUV 4:4:4.
// The chroma planes (Cb, Cr) come the same way, as the decoder gives them: for the
// segmentation of the robot by colour (the appearance composite).
// Streaming: one decoded frame is kept at a time.
#pragma once

#include "topocover/core/error.h"

#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace topocover {

// The range of 8-bit luma: full (0 to 255, as images and MJPEG) or limited (16 to
// 235, as most video).
enum class LumaRange { kFull, kLimited };

// Limited-range luma to full range (y - 16) * 255 / 219, rounded and saturated.
void StretchToFullRange(const cv::Mat& limited, cv::Mat* full);
// Limited-range chroma (16 to 240 about 128) to full range:
// (c - 128) * 255 / 224 + 128, rounded and saturated.
void StretchChromaToFullRange(const cv::Mat& limited, cv::Mat* full);

class VideoReader {
 public:
  // Any file FFmpeg demuxes and decodes (its best video stream).
  static Result<VideoReader> Open(const std::string& path);

  VideoReader(VideoReader&&) noexcept;
  VideoReader& operator=(VideoReader&&) noexcept;
  ~VideoReader();

  // The next frame's luma as CV_8UC1 (valid until the next call), in range(); false
  // at the end of the stream or when the file cannot be read further (then
  // `damage()` says why).
  bool Read(cv::Mat* luma);
  // Moves past the next frame without decoding it where every frame stands alone
  // (an intra-only codec, as MJPEG: its packet is read and dropped), else decodes
  // it. False at the end of the stream. For sampling frames spread over a video.
  bool Skip();
  // The range of the frame last read (its chroma's too).
  LumaRange range() const;
  // The chroma planes (Cb, Cr) of the frame last read, CV_8UC1 each at their own
  // resolution (half the width for 4:2:2, half each way for 4:2:0), in range()
  // (valid until the next read); false when the video has none (grey, or chroma
  // not stored as planes of its own, as NV12).
  bool Chroma(cv::Mat* cb, cv::Mat* cr) const;
  // Seconds from the stream's start of the frame last read (its presentation time),
  // or the frame's index over the frame rate when the container has no time.
  double time_s() const;
  double fps() const;
  // Frames in the stream as the container states it (or from its duration); 0 when
  // unknown.
  long long frame_count() const;
  // Whether libavcodec decodes this stream on more than one thread (frame or slice
  // threads: MPEG-4, H.264; not MJPEG).
  bool DecodesOnManyThreads() const;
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
