#include "topocover/evaluation/appearance_composite.h"

#include "topocover/vision/tracker.h"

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
  if (chroma_threshold < 0 || chroma_threshold > 510 ||
      !(shadow_min_ratio > 0 && shadow_min_ratio <= 1)) {
    if (error) *error = "appearance chroma threshold 0..510, shadow ratio above 0 to 1";
    return false;
  }
  return true;
}

AppearanceAccumulator::AppearanceAccumulator(const AppearanceOptions& o)
    : options_(o),
      kernel_(cv::getStructuringElement(
          cv::MORPH_ELLIPSE, cv::Size(2 * o.open_px + 1, 2 * o.open_px + 1))) {}

Status AppearanceAccumulator::Check(const TrackFrame& f) {
  const cv::Mat& grey = f.grey;
  auto size = [](const cv::Mat& m) {
    return std::to_string(m.cols) + " x " + std::to_string(m.rows);
  };
  if (grey.type() != CV_8UC1 || f.background.type() != CV_8UC1 ||
      grey.size() != f.background.size() ||
      (!united_.empty() && grey.size() != united_.size())) {
    return Error{
        "a frame is " + size(grey) + " but the background is " + size(f.background),
        "appearance"};
  }
  if (!f.cb.empty() &&
      (f.cb.type() != CV_8UC1 || f.cr.size() != f.cb.size() ||
       f.background_cb.size() != f.cb.size() || f.background_cr.size() != f.cb.size() ||
       f.cb.cols > grey.cols || f.cb.rows > grey.rows)) {
    return Error{"a frame's chroma is " + size(f.cb) + " but the background's is " +
                     size(f.background_cb) + " (the frame " + size(grey) + ")",
                 "appearance"};
  }
  if (united_.empty()) united_ = cv::Mat::zeros(grey.size(), CV_8U);
  return OkStatus();
}

void AppearanceAccumulator::Foreground(const TrackFrame& f, const cv::Rect& window,
                                       const Point2d& c, double radius_px) {
  const cv::Mat grey = f.grey(window), background = f.background(window);
  // The background at the frame's light here (most of the window is floor).
  const float gain = static_cast<float>(RelativeGain(grey, background, 2, &ratios_));
  const bool colour = !f.cb.empty() && options_.chroma_threshold > 0;
  const float t = static_cast<float>(options_.threshold),
              shadow = static_cast<float>(options_.shadow_min_ratio);
  const int tc = options_.chroma_threshold;
  // Within the top's image radius a pixel darker than the floor is the robot (its
  // blurred rim among them); beyond it, in the margin, it may be its shadow.
  const double r2 = radius_px * radius_px;
  // Each pixel's chroma sample: the plane's nearest (subsampled planes cover 2 x 1 or
  // 2 x 2 pixels each).
  std::vector<int>& column = chroma_column_;
  column.resize(static_cast<std::size_t>(window.width));
  if (colour) {
    for (int x = 0; x < window.width; ++x)
      column[x] = std::min(f.cb.cols - 1, (window.x + x) * f.cb.cols / f.grey.cols);
  }
  mask_.create(window.size(), CV_8U);
  for (int y = 0; y < window.height; ++y) {
    const uchar* g = grey.ptr<uchar>(y);
    const uchar* b = background.ptr<uchar>(y);
    uchar* m = mask_.ptr<uchar>(y);
    const int cy =
        colour ? std::min(f.cb.rows - 1, (window.y + y) * f.cb.rows / f.grey.rows) : 0;
    const uchar* cb = colour ? f.cb.ptr<uchar>(cy) : nullptr;
    const uchar* cr = colour ? f.cr.ptr<uchar>(cy) : nullptr;
    const uchar* bcb = colour ? f.background_cb.ptr<uchar>(cy) : nullptr;
    const uchar* bcr = colour ? f.background_cr.ptr<uchar>(cy) : nullptr;
    const double dy2 = (window.y + y - c.y) * (window.y + y - c.y);
    for (int x = 0; x < window.width; ++x) {
      const float lit = gain * b[x];  // the background's grey at the frame's light
      const float dy = g[x] - lit;
      bool robot = std::abs(dy) > t;
      if (colour) {
        // The chroma against the background's scaled to this pixel's light by g / b
        // (what a shadow or the light's change leaves), multiplied through by b.
        const int k = column[x], gi = g[x], bi = b[x];
        const int dc = std::abs(bi * (cb[k] - 128) - gi * (bcb[k] - 128)) +
                       std::abs(bi * (cr[k] - 128) - gi * (bcr[k] - 128));
        if (dc > tc * bi) {
          robot = true;
        } else if (robot && dy < 0 && g[x] >= shadow * lit &&
                   (window.x + x - c.x) * (window.x + x - c.x) + dy2 > r2) {
          robot = false;  // beyond the top, darker with the floor's chroma: a shadow
        }
      }
      m[x] = robot ? 255 : 0;
    }
  }
}

Status AppearanceAccumulator::AddTracked(const TrackFrame& frame, const Point2d& c,
                                         double radius_px) {
  if (Status s = Check(frame); !s) return s;
  const cv::Mat& grey = frame.grey;
  const int half = static_cast<int>(std::ceil(2.5 * radius_px)) + options_.open_px + 1;
  const cv::Rect window =
      cv::Rect(cvRound(c.x) - half, cvRound(c.y) - half, 2 * half + 1, 2 * half + 1) &
      cv::Rect(0, 0, grey.cols, grey.rows);
  if (window.area() == 0) return OkStatus();
  Foreground(frame, window, c, radius_px);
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
    const double dy = window.y + y - c.y;
    if (dy * dy > r * r) continue;
    // The row's pixels x with (x - c.x)^2 <= r^2 - dy^2.
    const double half_width = std::sqrt(r * r - dy * dy);
    const int x0 = std::max(0, static_cast<int>(std::ceil(c.x - half_width)) - window.x),
              x1 = std::min(disc_.cols - 1,
                            static_cast<int>(std::floor(c.x + half_width)) - window.x);
    if (x1 >= x0) disc_.row(y).colRange(x0, x1 + 1).setTo(255);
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
