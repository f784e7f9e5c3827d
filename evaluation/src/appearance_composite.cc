#include "topocover/evaluation/appearance_composite.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>

namespace topocover {

bool AppearanceOptions::IsValid(std::string* error) const {
  if (threshold < 1 || threshold > 254 || open_px < 0 || open_px > 20) {
    if (error) *error = "appearance threshold 1..254 and opening 0..20 px";
    return false;
  }
  return true;
}

Result<cv::Mat> AppearanceComposite(const std::string& video, const cv::Mat& background,
                                    const FloorCalibration& floor,
                                    const RectifyOptions& raster,
                                    const AppearanceOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) return Error{why, "appearance"};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(video, ec))
    return Error{"no such video file", video};
  cv::VideoCapture cap(video, cv::CAP_FFMPEG);
  if (!cap.isOpened()) return Error{"cannot open the video", video};
  Result<cv::Mat> map = RectificationMap(floor, raster);
  if (!map) return map.error();
  cv::Mat united = cv::Mat::zeros(map->size(), CV_8U);
  const cv::Mat kernel = cv::getStructuringElement(
      cv::MORPH_ELLIPSE, cv::Size(2 * o.open_px + 1, 2 * o.open_px + 1));
  cv::Mat frame, grey, diff, mask, warped;
  while (cap.read(frame)) {
    if (frame.size() != background.size()) {
      return Error{"a frame is " + std::to_string(frame.cols) + " x " +
                       std::to_string(frame.rows) + " but the background is " +
                       std::to_string(background.cols) + " x " +
                       std::to_string(background.rows),
                   video};
    }
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    cv::absdiff(grey, background, diff);
    cv::threshold(diff, mask, o.threshold, 255, cv::THRESH_BINARY);
    if (o.open_px > 0) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
    cv::remap(mask, warped, *map, cv::noArray(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
              cv::Scalar());
    cv::bitwise_or(united, warped, united);
  }
  return united;
}

double MaskIoU(const cv::Mat& a, const cv::Mat& b, const cv::Mat& region) {
  cv::Mat aa, bb, inter, uni;
  cv::bitwise_and(a > 0, region > 0, aa);
  cv::bitwise_and(b > 0, region > 0, bb);
  cv::bitwise_and(aa, bb, inter);
  cv::bitwise_or(aa, bb, uni);
  const int u = cv::countNonZero(uni);
  return u > 0 ? static_cast<double>(cv::countNonZero(inter)) / u : 1.0;
}

}  // namespace topocover
