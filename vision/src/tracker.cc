#include "topocover/vision/tracker.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace topocover {

bool TrackerOptions::IsValid(std::string* error) const {
  if (!(robot_diameter_mm > 0)) {
    if (error) *error = "--robot-diameter-mm must be positive";
    return false;
  }
  if (!(radius_px >= 0) || !(window_radii >= 1.5) || !(max_jump_radii > 0)) {
    if (error)
      *error = "radius must be >= 0, the window at least 1.5 radii, the jump limit > 0";
    return false;
  }
  if (!(min_confidence > 0 && min_confidence <= 1)) {
    if (error) *error = "minimum confidence must be in (0, 1]";
    return false;
  }
  return true;
}

double ImageRadius(const FloorCalibration& floor, const Point2d& c, double diameter_mm) {
  const Point2d centre = FloorToImage(floor, c);
  double sum = 0;
  const int n = 16;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    const Point2d p = FloorToImage(floor, {c.x + 0.5 * diameter_mm * std::cos(a),
                                           c.y + 0.5 * diameter_mm * std::sin(a)});
    sum += Distance(p, centre);
  }
  return sum / n;
}

cv::Mat MedianBackground(const std::vector<cv::Mat>& frames) {
  CV_Assert(!frames.empty());
  cv::Mat out(frames[0].size(), CV_8UC1);
  std::vector<uchar> v(frames.size());
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      for (std::size_t k = 0; k < frames.size(); ++k) v[k] = frames[k].at<uchar>(y, x);
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      out.at<uchar>(y, x) = v[v.size() / 2];
    }
  }
  return out;
}

bool IsForegroundDisc(const cv::Mat& diff, const CircleDetection& d) {
  // The robot differs from the background inside its circle and not just outside
  // it; an edge configuration that merely looks round (an occluder's corner, a
  // shadow's rim) fails this.
  double inside = 0, outside = 0;
  int n_in = 0, n_out = 0;
  const double r = d.radius_px;
  const int reach = static_cast<int>(std::ceil(1.7 * r));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int x = static_cast<int>(std::lround(d.centre_px.x)) + dx;
      const int y = static_cast<int>(std::lround(d.centre_px.y)) + dy;
      if (x < 0 || y < 0 || x >= diff.cols || y >= diff.rows) continue;
      const double q = std::hypot(x - d.centre_px.x, y - d.centre_px.y);
      if (q < 0.8 * r) {
        inside += diff.at<uchar>(y, x);
        ++n_in;
      } else if (q > 1.3 * r && q < 1.7 * r) {
        outside += diff.at<uchar>(y, x);
        ++n_out;
      }
    }
  }
  if (n_in == 0 || n_out == 0) return false;
  inside /= n_in;
  outside /= n_out;
  return inside >= 8.0 && outside <= 0.5 * inside;
}

Tracker::Tracker(const TrackerOptions& options, cv::Mat background,
                 const FloorCalibration* floor)
    : options_(options), background_(std::move(background)) {
  if (floor) floor_ = *floor;
}

double Tracker::RadiusAt(const std::optional<Point2d>& pixel) const {
  if (options_.radius_px > 0 || !floor_) return options_.radius_px;
  const Point2d at = pixel ? *pixel : Point2d{floor_->camera.cx, floor_->camera.cy};
  const std::optional<Point2d> f = ImageToFloor(*floor_, at);
  return f ? ImageRadius(*floor_, *f, options_.robot_diameter_mm) : options_.radius_px;
}

TrackPoint Tracker::Process(const cv::Mat& frame, long long index, double t_s) {
  TrackPoint p;
  p.frame = index;
  p.t_s = t_s;
  p.u_px = p.v_px = std::nan("");
  // Prediction: constant velocity over the last two tracked frames.
  std::optional<Point2d> predicted;
  if (!recent_.empty()) {
    const TrackPoint& a = recent_.back();
    predicted = Point2d{a.u_px, a.v_px};
    if (recent_.size() == 2) {
      const TrackPoint& b = recent_.front();
      const double dt = a.t_s - b.t_s;
      if (dt > 0) {
        const double k = (t_s - a.t_s) / dt;
        predicted =
            Point2d{a.u_px + k * (a.u_px - b.u_px), a.v_px + k * (a.v_px - b.v_px)};
      }
    }
  }
  CircleHoughOptions h;
  h.radius_px = RadiusAt(predicted);
  h.radius_tolerance_px = std::max(1.0, 0.15 * h.radius_px);
  h.edge_threshold = options_.edge_threshold;
  h.min_confidence = options_.min_confidence;
  // Only the part of the frame around the prediction is converted and compared
  // with the background (the whole frame at the start and after a loss).
  const cv::Rect full(0, 0, frame.cols, frame.rows);
  cv::Rect roi = full, window;
  if (predicted) {
    const int half = static_cast<int>(std::ceil(options_.window_radii * h.radius_px));
    window = cv::Rect(static_cast<int>(predicted->x) - half,
                      static_cast<int>(predicted->y) - half, 2 * half + 1, 2 * half + 1);
    const int pad = static_cast<int>(std::ceil(2.0 * h.radius_px)) + 4;
    roi = cv::Rect(window.x - pad, window.y - pad, window.width + 2 * pad,
                   window.height + 2 * pad) &
          full;
    window -= roi.tl();
  }
  if (roi.area() == 0) {
    recent_.clear();
    return p;
  }
  if (frame.channels() == 3) {
    cv::cvtColor(frame(roi), grey_, cv::COLOR_BGR2GRAY);
  } else {
    grey_ = frame(roi);
  }
  cv::absdiff(grey_, background_(roi), diff_);
  std::optional<CircleDetection> d = DetectCircle(diff_, h, window);
  if (d && !IsForegroundDisc(diff_, *d)) d.reset();
  if (d) {
    d->centre_px.x += roi.x;
    d->centre_px.y += roi.y;
  }
  if (d && predicted &&
      Distance(d->centre_px, *predicted) > options_.max_jump_radii * h.radius_px) {
    d.reset();
  }
  if (!d) {
    recent_.clear();  // lost: search the whole frame next time
    return p;
  }
  p.u_px = d->centre_px.x;
  p.v_px = d->centre_px.y;
  p.confidence = d->confidence;
  p.lost = false;
  if (floor_) p.floor_mm = ImageToFloor(*floor_, d->centre_px);
  recent_.push_back(p);
  if (recent_.size() > 2) recent_.erase(recent_.begin());
  return p;
}

}  // namespace topocover
