#include "topocover/vision/tracker.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace topocover {

bool TrackerOptions::IsValid(std::string* error) const {
  if (!(robot_diameter_mm > 0 && robot_diameter_mm <= 1e5)) {
    if (error) *error = "the robot's diameter must be in (0, 100000] mm";
    return false;
  }
  if (!(robot_height_mm >= 0 && robot_height_mm <= 1e4)) {
    if (error) *error = "the robot's height must be in [0, 10000] mm";
    return false;
  }
  if (!(mark_height_mm <= 1e4)) {
    if (error) *error = "the mark's height must be at most 10000 mm";
    return false;
  }
  if (!(radius_px >= 0) || !(min_window_radii >= 1.5) ||
      !(window_radii >= min_window_radii) || !(max_jump_radii > 0)) {
    if (error)
      *error =
          "radius must be >= 0, the window at least 1.5 radii (and its largest at least "
          "its smallest), the jump limit > 0";
    return false;
  }
  if (!(min_confidence > 0 && min_confidence <= 1) ||
      !(min_tracking_confidence > 0 && min_tracking_confidence <= min_confidence) ||
      !(near_radii >= 0 && near_radii <= max_jump_radii)) {
    if (error)
      *error =
          "minimum confidence must be in (0, 1], the tracking one in (0, the minimum], "
          "the near distance in [0, the jump limit]";
    return false;
  }
  if (!(coast_s >= 0 && coast_s <= 3600) ||
      !(min_coasting_confidence >= min_tracking_confidence &&
        min_coasting_confidence <= min_confidence)) {
    if (error)
      *error =
          "the coasting time must be 0 to 3600 s, its confidence between the tracking "
          "one and the minimum";
    return false;
  }
  if (mark_polarity < -1 || mark_polarity > 1 || !(mark_offset > 0 && mark_offset < 1) ||
      !(mark_min_contrast >= 0)) {
    if (error)
      *error = "the mark: polarity -1, 0 or 1, offset in (0, 1) radii, contrast >= 0";
    return false;
  }
  return true;
}

std::optional<double> MarkDirection(const cv::Mat& grey, const Point2d& centre,
                                    double ring_px, int polarity, double min_contrast) {
  constexpr int kSamples = 72;
  std::array<double, kSamples> v{};
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < kSamples; ++k) {
    const double a = 2 * std::numbers::pi * k / kSamples;
    const double x = centre.x + ring_px * std::cos(a),
                 y = centre.y + ring_px * std::sin(a);
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= grey.cols || y0 + 1 >= grey.rows)
      return std::nullopt;
    const double fx = x - x0, fy = y - y0;
    auto at = [&](int i, int j) {
      return static_cast<double>(grey.at<std::uint8_t>(j, i));
    };
    v[k] = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
           fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
    lo = std::min(lo, v[k]);
    hi = std::max(hi, v[k]);
  }
  if (hi - lo < min_contrast) return std::nullopt;
  // The circular mean of the samples on the mark's side of the ring's midpoint,
  // weighted by how far they are past it.
  const double mid = 0.5 * (lo + hi);
  double sx = 0, sy = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double w = polarity * (v[k] - mid);
    if (w <= 0) continue;
    const double a = 2 * std::numbers::pi * k / kSamples;
    sx += w * std::cos(a);
    sy += w * std::sin(a);
  }
  if (std::hypot(sx, sy) < 1e-9) return std::nullopt;
  return std::atan2(sy, sx);
}

double ImageRadius(const FloorCalibration& floor, const Point2d& c, double diameter_mm,
                   double height_mm) {
  const Point2d centre = FloorToImage(floor, c, height_mm);
  double sum = 0;
  const int n = 16;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    const Point2d p = FloorToImage(
        floor,
        {c.x + 0.5 * diameter_mm * std::cos(a), c.y + 0.5 * diameter_mm * std::sin(a)},
        height_mm);
    sum += Distance(p, centre);
  }
  return sum / n;
}

std::optional<Point2d> HoughCirclesBaseline(const cv::Mat& frame, double radius_px,
                                            LumaRange range) {
  cv::Mat grey, blurred;
  if (frame.channels() == 3)
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  else if (range == LumaRange::kLimited)
    StretchToFullRange(frame, &grey);
  else
    grey = frame;
  cv::GaussianBlur(grey, blurred, cv::Size(7, 7), 1.5);
  std::vector<cv::Vec3f> circles;
  cv::HoughCircles(blurred, circles, cv::HOUGH_GRADIENT, 1, grey.cols, 100, 20,
                   static_cast<int>(radius_px * 0.8),
                   static_cast<int>(std::ceil(radius_px * 1.2)));
  if (circles.empty()) return std::nullopt;
  return Point2d{circles[0][0], circles[0][1]};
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
  // shadow's rim) fails this. The ring may be partly foreground too (the robot's
  // shadow, an arm beside it): half of it must be background.
  double inside = 0;
  int n_in = 0;
  std::vector<uchar> ring;
  const double r = d.radius_px;
  const int reach = static_cast<int>(std::ceil(1.7 * r));
  const double in2 = 0.64 * r * r, out_lo2 = 1.69 * r * r, out_hi2 = 2.89 * r * r;
  const int x0 = static_cast<int>(std::lround(d.centre_px.x)),
            y0 = static_cast<int>(std::lround(d.centre_px.y));
  for (int y = std::max(0, y0 - reach); y <= std::min(diff.rows - 1, y0 + reach); ++y) {
    const uchar* row = diff.ptr<uchar>(y);
    const double ddy = y - d.centre_px.y;
    for (int x = std::max(0, x0 - reach); x <= std::min(diff.cols - 1, x0 + reach); ++x) {
      const double ddx = x - d.centre_px.x, q2 = ddx * ddx + ddy * ddy;
      if (q2 < in2) {
        inside += row[x];
        ++n_in;
      } else if (q2 > out_lo2 && q2 < out_hi2) {
        ring.push_back(row[x]);
      }
    }
  }
  if (n_in == 0 || ring.empty()) return false;
  inside /= n_in;
  const std::size_t half = ring.size() / 2;
  std::nth_element(ring.begin(), ring.begin() + half, ring.end());
  return inside >= 8.0 && ring[half] <= 0.5 * inside;
}

double RelativeGain(const cv::Mat& frame, const cv::Mat& background, int step,
                    std::vector<float>* ratios) {
  ratios->clear();
  for (int y = step / 2; y < frame.rows; y += step) {
    const uchar* f = frame.ptr<uchar>(y);
    const uchar* b = background.ptr<uchar>(y);
    for (int x = step / 2; x < frame.cols; x += step) {
      if (b[x] >= 16) ratios->push_back(static_cast<float>(f[x]) / b[x]);
    }
  }
  if (ratios->empty()) return 1.0;
  const auto mid = ratios->begin() + static_cast<std::ptrdiff_t>(ratios->size() / 2);
  std::nth_element(ratios->begin(), mid, ratios->end());
  return *mid;
}

Tracker::Tracker(const TrackerOptions& options, cv::Mat background,
                 const FloorCalibration* floor)
    : options_(options), background_(std::move(background)) {
  if (floor) floor_ = *floor;
}

double Tracker::RadiusAt(const std::optional<Point2d>& pixel) {
  if (options_.radius_px > 0 || !floor_) return options_.radius_px;
  const Point2d at = pixel ? *pixel : Point2d{floor_->camera.cx, floor_->camera.cy};
  // The image radius changes slowly over the frame: computed once per block of
  // kRadiusBlock x kRadiusBlock pixels (at the block's centre) and kept.
  const int cols = floor_->camera.width / kRadiusBlock + 1,
            rows = floor_->camera.height / kRadiusBlock + 1;
  const int bx = std::clamp(static_cast<int>(at.x) / kRadiusBlock, 0, cols - 1),
            by = std::clamp(static_cast<int>(at.y) / kRadiusBlock, 0, rows - 1);
  if (radius_cache_.empty())
    radius_cache_.assign(static_cast<std::size_t>(cols * rows), -1.0);
  double& cached = radius_cache_[static_cast<std::size_t>(by * cols + bx)];
  if (cached < 0) {
    const Point2d centre{(bx + 0.5) * kRadiusBlock, (by + 0.5) * kRadiusBlock};
    const double h = options_.robot_height_mm;
    const std::optional<Point2d> f = ImageToFloor(*floor_, centre, h);
    cached =
        f ? ImageRadius(*floor_, *f, options_.robot_diameter_mm, h) : options_.radius_px;
  }
  return cached;
}

void Tracker::SetBase(const Point2d& top, CircleHoughOptions* h) const {
  h->base_offset_px = {0, 0};
  h->base_radius_px = 0;
  if (options_.robot_height_mm <= 0 || !floor_) return;
  const std::optional<Point2d> under =
      ImageToFloor(*floor_, top, options_.robot_height_mm);
  if (!under) return;
  const Point2d base = FloorToImage(*floor_, *under, 0.0);
  const Point2d offset{base.x - top.x, base.y - top.y};
  if (std::hypot(offset.x, offset.y) < 0.05) return;
  h->base_offset_px = offset;
  h->base_radius_px = ImageRadius(*floor_, *under, options_.robot_diameter_mm, 0.0);
}

std::optional<CircleDetection> Tracker::Search(const cv::Mat& frame, LumaRange range,
                                               const CircleHoughOptions& h,
                                               const std::optional<Point2d>& centre,
                                               double half_px) {
  // Only the part of the frame around `centre` is converted and compared with the
  // background (the whole frame without one).
  const cv::Rect full(0, 0, frame.cols, frame.rows);
  cv::Rect roi = full, window;
  if (centre) {
    const int half = static_cast<int>(std::ceil(half_px));
    window = cv::Rect(static_cast<int>(centre->x) - half,
                      static_cast<int>(centre->y) - half, 2 * half + 1, 2 * half + 1);
    // Room around the window for the detector's gradients (radius + tolerance) and
    // the foreground check (1.7 radii).
    const int pad = static_cast<int>(std::ceil(std::max(
                        1.7 * h.radius_px, h.radius_px + h.radius_tolerance_px + 2.0))) +
                    2;
    roi = cv::Rect(window.x - pad, window.y - pad, window.width + 2 * pad,
                   window.height + 2 * pad) &
          full;
    window -= roi.tl();
  }
  if (roi.area() == 0) return std::nullopt;
  roi_ = roi;
  if (frame.channels() == 3) {
    cv::cvtColor(frame(roi), grey_, cv::COLOR_BGR2GRAY);
  } else if (range == LumaRange::kLimited) {
    StretchToFullRange(frame(roi), &grey_);
  } else {
    grey_ = frame(roi);
  }
  // The background at this frame's light (a drift, a flicker).
  const double gain = RelativeGain(grey_, background_(roi), 3, &ratios_);
  background_(roi).convertTo(reference_, CV_8U, gain);
  cv::absdiff(grey_, reference_, diff_);
  std::optional<CircleDetection> d = DetectCircle(grey_, h, window, &reference_);
  if (d && !IsForegroundDisc(diff_, *d)) d.reset();
  if (d) {
    d->centre_px.x += roi.x;
    d->centre_px.y += roi.y;
  }
  return d;
}

void Tracker::ReadHeading(const CircleDetection& d, const cv::Rect& roi,
                          TrackPoint* p) const {
  // The mark's ring round the robot's axis where the mark is: the top's centre, or
  // the axis's point at the mark's own height.
  const bool own_height = options_.mark_height_mm >= 0 && floor_ && p->floor_mm &&
                          options_.mark_height_mm != options_.robot_height_mm;
  const double height = own_height ? options_.mark_height_mm : options_.robot_height_mm;
  Point2d centre = d.centre_px;
  double radius = d.radius_px;
  if (own_height) {
    centre = FloorToImage(*floor_, *p->floor_mm, height);
    radius = ImageRadius(*floor_, *p->floor_mm, options_.robot_diameter_mm, height);
  }
  const Point2d local{centre.x - roi.x, centre.y - roi.y};
  const std::optional<double> a =
      MarkDirection(grey_, local, options_.mark_offset * radius, options_.mark_polarity,
                    options_.mark_min_contrast);
  if (!a) return;
  if (!floor_ || !p->floor_mm) {
    p->heading_rad = *a;
    return;
  }
  // The image direction carried onto the floor through the calibration, at the
  // mark's height.
  const Point2d ahead{centre.x + 0.5 * radius * std::cos(*a),
                      centre.y + 0.5 * radius * std::sin(*a)};
  const std::optional<Point2d> under = ImageToFloor(*floor_, centre, height);
  const std::optional<Point2d> f = ImageToFloor(*floor_, ahead, height);
  if (under && f) p->heading_rad = std::atan2(f->y - under->y, f->x - under->x);
}

TrackPoint Tracker::Process(const cv::Mat& frame, long long index, double t_s,
                            LumaRange range) {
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
  // Lost not long ago: searched for around where it was last seen.
  const bool coasting = !predicted && last_seen_ &&
                        t_s - last_seen_->t_s <= options_.coast_s &&
                        t_s >= last_seen_->t_s;
  const std::optional<Point2d> around =
      predicted  ? predicted
      : coasting ? std::optional<Point2d>(Point2d{last_seen_->u_px, last_seen_->v_px})
                 : std::nullopt;
  CircleHoughOptions h;
  h.radius_px = RadiusAt(around);
  h.radius_tolerance_px = std::max(1.0, 0.15 * h.radius_px);
  h.edge_threshold = options_.edge_threshold;
  if (around) SetBase(*around, &h);
  std::optional<CircleDetection> d;
  if (around) {
    // Near where it must be, a partial outline will do: how near is checked below.
    h.min_confidence =
        predicted ? options_.min_tracking_confidence : options_.min_coasting_confidence;
    const double most = options_.window_radii * h.radius_px;
    const double gated = recent_.size() == 2 ? options_.min_window_radii * h.radius_px +
                                                   4.0 * last_error_px_
                                             : most;
    d = Search(frame, range, h, around, std::min(most, gated));
    if (d) {
      const double off = Distance(d->centre_px, *around);
      const bool near = predicted ? off <= options_.near_radii * h.radius_px : true;
      if ((predicted && off > options_.max_jump_radii * h.radius_px) ||
          (d->confidence < options_.min_confidence && !near)) {
        d.reset();
      }
    }
  }
  if (!d && !predicted) {
    // Not tracked: the whole frame, for a whole outline. A tall robot's outline is
    // looked for as a circle first (its side, towards the camera's nadir, changes
    // with where it is), then measured where it was found as its top and base.
    const bool tall = options_.robot_height_mm > 0 && floor_;
    h.min_confidence = tall ? options_.min_tracking_confidence : options_.min_confidence;
    h.base_offset_px = {0, 0};
    if (tall) h.radius_px = RadiusAt(std::nullopt);
    d = Search(frame, range, h, std::nullopt, 0.0);
    if (d && tall) {
      const Point2d at = d->centre_px;
      SetBase(at, &h);
      h.radius_px = RadiusAt(at);
      h.min_confidence = options_.min_confidence;
      d = Search(frame, range, h, at, 2.0);
    }
  }
  if (!d) {
    recent_.clear();  // lost: searched for around the last position, then everywhere
    return p;
  }
  if (d->confidence >= options_.min_confidence) {
    // A whole outline measures the radius: how it compares with the calibration's
    // is learnt (the edges' blur moves them a little), for the partial ones.
    const double ratio = d->radius_px / h.radius_px;
    radius_ratio_ = radius_ratio_ > 0 ? 0.9 * radius_ratio_ + 0.1 * ratio : ratio;
  } else if (radius_ratio_ > 0) {
    // A partial outline: its centre fitted again with the radius held at what the
    // whole ones measure, which a part of a circle cannot pin down.
    CircleHoughOptions held = h;
    held.radius_px = radius_ratio_ * h.radius_px;
    held.base_radius_px = radius_ratio_ * h.base_radius_px;
    held.hold_radius = true;
    held.min_confidence = options_.min_tracking_confidence;
    const Point2d local{d->centre_px.x - roi_.x, d->centre_px.y - roi_.y};
    const cv::Rect at(static_cast<int>(local.x) - 2, static_cast<int>(local.y) - 2, 5, 5);
    if (std::optional<CircleDetection> again =
            DetectCircle(grey_, held, at, &reference_)) {
      again->centre_px.x += roi_.x;
      again->centre_px.y += roi_.y;
      if (Distance(again->centre_px, d->centre_px) <= 0.5 * h.radius_px) d = again;
    }
  }
  const cv::Rect roi = roi_;
  last_error_px_ = predicted ? Distance(d->centre_px, *predicted) : 0.0;
  p.u_px = d->centre_px.x;
  p.v_px = d->centre_px.y;
  p.confidence = d->confidence;
  p.sigma_px = d->centre_sigma_px;
  p.lost = false;
  if (floor_) p.floor_mm = ImageToFloor(*floor_, d->centre_px, options_.robot_height_mm);
  if (options_.mark_polarity != 0) ReadHeading(*d, roi, &p);
  recent_.push_back(p);
  if (recent_.size() > 2) recent_.erase(recent_.begin());
  last_seen_ = p;
  return p;
}

}  // namespace topocover
