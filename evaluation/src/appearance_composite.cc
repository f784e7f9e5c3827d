#include "topocover/evaluation/appearance_composite.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace topocover {

bool AppearanceOptions::IsValid(std::string* error) const {
  if (threshold < 1 || threshold > 254 || open_px < 0 || open_px > 20 ||
      !(shape_margin_px >= 0 && shape_margin_px <= 20)) {
    if (error)
      *error = "appearance threshold 1..254, opening 0..20 px, shape margin 0..20 px";
    return false;
  }
  return true;
}

AppearanceAccumulator::AppearanceAccumulator(const AppearanceOptions& o)
    : options_(o),
      kernel_(cv::getStructuringElement(
          cv::MORPH_ELLIPSE, cv::Size(2 * o.open_px + 1, 2 * o.open_px + 1))) {}

Status AppearanceAccumulator::Check(const cv::Mat& grey, const cv::Mat& background) {
  if (grey.size() != background.size() ||
      (!united_.empty() && grey.size() != united_.size())) {
    return Error{"a frame is " + std::to_string(grey.cols) + " x " +
                     std::to_string(grey.rows) + " but the background is " +
                     std::to_string(background.cols) + " x " +
                     std::to_string(background.rows),
                 "appearance"};
  }
  if (united_.empty()) united_ = cv::Mat::zeros(grey.size(), CV_8U);
  return OkStatus();
}

Status AppearanceAccumulator::AddTracked(const cv::Mat& grey, const cv::Mat& background,
                                         const Point2d& c, double radius_px) {
  if (Status s = Check(grey, background); !s) return s;
  const int half = static_cast<int>(std::ceil(2.5 * radius_px)) + options_.open_px + 1;
  const cv::Rect window =
      cv::Rect(cvRound(c.x) - half, cvRound(c.y) - half, 2 * half + 1, 2 * half + 1) &
      cv::Rect(0, 0, grey.cols, grey.rows);
  if (window.area() == 0) return OkStatus();
  cv::absdiff(grey(window), background(window), diff_);
  cv::threshold(diff_, mask_, options_.threshold, 255, cv::THRESH_BINARY);
  if (options_.open_px > 0) cv::morphologyEx(mask_, mask_, cv::MORPH_OPEN, kernel_);
  // The foreground pixel nearest the centre, within half a radius.
  const cv::Point at(cvRound(c.x) - window.x, cvRound(c.y) - window.y);
  const int reach = std::max(1, static_cast<int>(0.5 * radius_px));
  cv::Point seed(-1, -1);
  int best = reach * reach + 1;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const cv::Point q = at + cv::Point(dx, dy);
      if (q.x < 0 || q.y < 0 || q.x >= mask_.cols || q.y >= mask_.rows) continue;
      if (mask_.at<uchar>(q) && dx * dx + dy * dy < best) {
        best = dx * dx + dy * dy;
        seed = q;
      }
    }
  }
  if (seed.x < 0) return OkStatus();
  fill_ = cv::Mat::zeros(mask_.rows + 2, mask_.cols + 2, CV_8U);
  cv::floodFill(mask_, fill_, seed, cv::Scalar(255), nullptr, cv::Scalar(0),
                cv::Scalar(0), 8 | cv::FLOODFILL_MASK_ONLY | (255 << 8));
  // Within the robot's top: a disc at the tracked centre.
  cv::Mat robot = fill_(cv::Rect(1, 1, mask_.cols, mask_.rows));
  disc_ = cv::Mat::zeros(mask_.size(), CV_8U);
  const double r = radius_px + options_.shape_margin_px;
  // Pixels whose centre lies within the disc (cv::circle's fill also takes the pixels
  // its outline passes through: half a pixel more all round).
  for (int y = 0; y < disc_.rows; ++y) {
    auto* row = disc_.ptr<uchar>(y);
    const double dy = window.y + y - c.y;
    for (int x = 0; x < disc_.cols; ++x) {
      const double dx = window.x + x - c.x;
      if (dx * dx + dy * dy <= r * r) row[x] = 255;
    }
  }
  cv::bitwise_and(robot, disc_, robot);
  // Its holes and notches filled (a floor feature of the robot's grey under it): the
  // top is convex, so is what is seen of it.
  cv::findNonZero(robot, points_);
  if (points_.size() >= 3) {
    cv::convexHull(points_, hull_);
    cv::fillConvexPoly(robot, hull_, cv::Scalar(255), cv::LINE_8);
    cv::bitwise_and(robot, disc_, robot);  // the fill's edge pixels may stand past it
  }
  cv::Mat region = united_(window);
  cv::bitwise_or(region, robot, region);
  return OkStatus();
}

Result<cv::Mat> AppearanceAccumulator::Composite(const FloorCalibration& floor,
                                                 const RectifyOptions& raster,
                                                 double height_mm) const {
  Result<cv::Mat> map = RectificationMap(floor, raster, height_mm);
  if (!map) return map.error();
  if (united_.empty()) return cv::Mat(cv::Mat::zeros(map->size(), CV_8U));
  cv::Mat warped;
  cv::remap(united_, warped, *map, cv::noArray(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
            cv::Scalar());
  return warped;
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
