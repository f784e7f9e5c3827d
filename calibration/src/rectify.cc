#include "topocover/calibration/rectify.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace topocover {

bool RectifyOptions::IsValid(std::string* error) const {
  if (!(mm_per_px > 0)) {
    if (error) *error = "mm per pixel must be positive";
    return false;
  }
  if (!(max_mm.x > min_mm.x && max_mm.y > min_mm.y)) {
    if (error) *error = "the floor rectangle is empty";
    return false;
  }
  const double w = (max_mm.x - min_mm.x) / mm_per_px,
               h = (max_mm.y - min_mm.y) / mm_per_px;
  if (w * h > 1e8) {
    if (error) *error = "the rectified image would exceed 100 million pixels";
    return false;
  }
  return true;
}

Point2d FloorToRectified(const RectifyOptions& o, const Point2d& p) {
  return {(p.x - o.min_mm.x) / o.mm_per_px - 0.5, (o.max_mm.y - p.y) / o.mm_per_px - 0.5};
}

Point2d RectifiedToFloor(const RectifyOptions& o, const Point2d& px) {
  return {o.min_mm.x + (px.x + 0.5) * o.mm_per_px,
          o.max_mm.y - (px.y + 0.5) * o.mm_per_px};
}

Result<cv::Mat> RectificationMap(const FloorCalibration& floor, const RectifyOptions& o,
                                 double height_mm) {
  std::string why;
  if (!o.IsValid(&why)) return Error{why, "rectification"};
  const int w = static_cast<int>(std::ceil((o.max_mm.x - o.min_mm.x) / o.mm_per_px));
  const int h = static_cast<int>(std::ceil((o.max_mm.y - o.min_mm.y) / o.mm_per_px));
  cv::Mat map(h, w, CV_32FC2);
  for (int r = 0; r < h; ++r) {
    auto* row = map.ptr<cv::Vec2f>(r);
    for (int c = 0; c < w; ++c) {
      const Point2d px =
          FloorToImage(floor, RectifiedToFloor(o, {double(c), double(r)}), height_mm);
      row[c] = cv::Vec2f(static_cast<float>(px.x), static_cast<float>(px.y));
    }
  }
  return map;
}

Result<cv::Mat> RectifyFrame(const cv::Mat& frame, const FloorCalibration& floor,
                             const RectifyOptions& o) {
  if (frame.empty()) return Error{"empty frame", "rectification"};
  if (Status s =
          CheckImageSize(floor.camera, frame.cols, frame.rows, "frame", "rectification");
      !s) {
    return s.error();
  }
  Result<cv::Mat> map = RectificationMap(floor, o);
  if (!map) return map.error();
  cv::Mat out;
  cv::remap(frame, out, *map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar());
  return out;
}

}  // namespace topocover
