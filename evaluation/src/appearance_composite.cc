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

AppearanceAccumulator::AppearanceAccumulator(const AppearanceOptions& o)
    : options_(o),
      kernel_(cv::getStructuringElement(
          cv::MORPH_ELLIPSE, cv::Size(2 * o.open_px + 1, 2 * o.open_px + 1))) {}

Status AppearanceAccumulator::Add(const cv::Mat& grey, const cv::Mat& background) {
  if (grey.size() != background.size() ||
      (!united_.empty() && grey.size() != united_.size())) {
    return Error{"a frame is " + std::to_string(grey.cols) + " x " +
                     std::to_string(grey.rows) + " but the background is " +
                     std::to_string(background.cols) + " x " +
                     std::to_string(background.rows),
                 "appearance"};
  }
  if (united_.empty()) united_ = cv::Mat::zeros(grey.size(), CV_8U);
  cv::absdiff(grey, background, diff_);
  cv::threshold(diff_, mask_, options_.threshold, 255, cv::THRESH_BINARY);
  if (options_.open_px > 0) cv::morphologyEx(mask_, mask_, cv::MORPH_OPEN, kernel_);
  cv::bitwise_or(united_, mask_, united_);
  return OkStatus();
}

Result<cv::Mat> AppearanceAccumulator::Composite(const FloorCalibration& floor,
                                                 const RectifyOptions& raster) const {
  Result<cv::Mat> map = RectificationMap(floor, raster);
  if (!map) return map.error();
  if (united_.empty()) return cv::Mat(cv::Mat::zeros(map->size(), CV_8U));
  cv::Mat warped;
  cv::remap(united_, warped, *map, cv::noArray(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
            cv::Scalar());
  return warped;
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
  AppearanceAccumulator acc(o);
  cv::Mat frame, grey;
  while (cap.read(frame)) {
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    if (Status s = acc.Add(grey, background); !s) return Error{s.error().message, video};
  }
  return acc.Composite(floor, raster);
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
