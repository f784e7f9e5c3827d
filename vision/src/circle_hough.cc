#include "topocover/vision/circle_hough.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace topocover {
namespace {

struct Edge {
  double x, y;    // sub-pixel edge position
  double gx, gy;  // unit gradient
};

// Edge points of `image` within `roi`: local maxima of the gradient magnitude along
// the gradient direction, located to sub-pixel by a parabola through three samples.
std::vector<Edge> Edges(const cv::Mat& gx, const cv::Mat& gy, const cv::Mat& mag,
                        cv::Rect roi, double threshold) {
  std::vector<Edge> edges;
  auto sample = [&](double x, double y) {
    const int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
    if (xi < 0 || yi < 0 || xi + 1 >= mag.cols || yi + 1 >= mag.rows) return 0.0f;
    const float ax = static_cast<float>(x - xi), ay = static_cast<float>(y - yi);
    const float* r0 = mag.ptr<float>(yi);
    const float* r1 = mag.ptr<float>(yi + 1);
    return (1 - ay) * ((1 - ax) * r0[xi] + ax * r0[xi + 1]) +
           ay * ((1 - ax) * r1[xi] + ax * r1[xi + 1]);
  };
  for (int y = std::max(roi.y, 1); y < std::min(roi.y + roi.height, mag.rows - 1); ++y) {
    const float* m = mag.ptr<float>(y);
    const float* dx = gx.ptr<float>(y);
    const float* dy = gy.ptr<float>(y);
    for (int x = std::max(roi.x, 1); x < std::min(roi.x + roi.width, mag.cols - 1); ++x) {
      const float g = m[x];
      if (g < threshold) continue;
      const double ux = dx[x] / g, uy = dy[x] / g;
      const double before = sample(x - ux, y - uy), after = sample(x + ux, y + uy);
      if (g < before || g <= after) continue;  // not the ridge
      const double denom = before - 2.0 * g + after;
      const double offset = denom < 0 ? 0.5 * (before - after) / denom : 0.0;
      edges.push_back({x + offset * ux, y + offset * uy, ux, uy});
    }
  }
  return edges;
}

}  // namespace

bool CircleHoughOptions::IsValid(std::string* error) const {
  if (!(radius_px >= 2.0) || !(radius_px <= 1000.0)) {
    if (error) *error = "the robot's radius must be 2 to 1000 pixels";
    return false;
  }
  if (!(radius_tolerance_px >= 0) || radius_tolerance_px >= radius_px) {
    if (error) *error = "the radius tolerance must be in [0, radius)";
    return false;
  }
  if (!(min_confidence > 0 && min_confidence <= 1)) {
    if (error) *error = "the minimum confidence must be in (0, 1]";
    return false;
  }
  return true;
}

std::optional<CircleDetection> DetectCircle(const cv::Mat& image,
                                            const CircleHoughOptions& o,
                                            cv::Rect window) {
  CV_Assert(image.type() == CV_8UC1);
  const cv::Rect full(0, 0, image.cols, image.rows);
  window = window.area() > 0 ? (window & full) : full;
  if (window.area() == 0) return std::nullopt;
  // Gradients on the window grown by the radius, so edges of a circle centred at
  // the window's border still vote.
  const int pad = static_cast<int>(std::ceil(o.radius_px + o.radius_tolerance_px)) + 2;
  const cv::Rect area = cv::Rect(window.x - pad, window.y - pad, window.width + 2 * pad,
                                 window.height + 2 * pad) &
                        full;
  cv::Mat roi = image(area), gx, gy, mag;
  cv::Sobel(roi, gx, CV_32F, 1, 0, 3);
  cv::Sobel(roi, gy, CV_32F, 0, 1, 3);
  cv::magnitude(gx, gy, mag);
  // Sobel 3 x 3 has gain 8 over a unit step: scale to grey levels.
  mag *= 0.125f;
  gx *= 0.125f;
  gy *= 0.125f;
  const std::vector<Edge> edges =
      Edges(gx, gy, mag, cv::Rect(0, 0, area.width, area.height), o.edge_threshold);
  if (edges.empty()) return std::nullopt;

  // Votes, both ways along the gradient (the robot may be darker or lighter than the
  // floor), for radii across the tolerance; the accumulator is the window.
  cv::Mat acc = cv::Mat::zeros(window.height, window.width, CV_32F);
  const double wx = window.x - area.x, wy = window.y - area.y;
  const int steps = std::max(1, static_cast<int>(std::ceil(2 * o.radius_tolerance_px)));
  for (const Edge& e : edges) {
    for (int s = 0; s <= steps; ++s) {
      const double r =
          o.radius_px - o.radius_tolerance_px + 2 * o.radius_tolerance_px * s / steps;
      for (int sign : {-1, 1}) {
        const int cx = static_cast<int>(std::lround(e.x + sign * r * e.gx - wx));
        const int cy = static_cast<int>(std::lround(e.y + sign * r * e.gy - wy));
        if (cx >= 0 && cy >= 0 && cx < acc.cols && cy < acc.rows)
          acc.at<float>(cy, cx) += 1.0f;
      }
    }
  }
  cv::GaussianBlur(acc, acc, cv::Size(5, 5), 1.0);
  cv::Point peak;
  double best = 0;
  cv::minMaxLoc(acc, nullptr, &best, nullptr, &peak);
  if (best <= 0) return std::nullopt;

  // Refine: the edge points near the peak's circle whose gradient is radial, then a
  // geometric least-squares circle fit (Gauss-Newton on centre and radius).
  double cx = peak.x + wx, cy = peak.y + wy, r = o.radius_px;
  std::vector<const Edge*> support;
  for (int it = 0; it < 10; ++it) {
    support.clear();
    for (const Edge& e : edges) {
      const double dx = e.x - cx, dy = e.y - cy, d = std::hypot(dx, dy);
      if (d < 1e-9 || std::abs(d - r) > 2.0) continue;
      if (std::abs(dx * e.gx + dy * e.gy) / d < 0.8) continue;  // not radial
      support.push_back(&e);
    }
    if (support.size() < 8) return std::nullopt;
    // Normal equations of the linearised distances d_i - r.
    cv::Matx33d a = cv::Matx33d::zeros();
    cv::Vec3d b(0, 0, 0);
    for (const Edge* e : support) {
      const double dx = e->x - cx, dy = e->y - cy, d = std::hypot(dx, dy);
      const cv::Vec3d j(-dx / d, -dy / d, -1.0);
      const double res = d - r;
      a += j * j.t();
      b += j * res;
    }
    cv::Vec3d step;
    if (!cv::solve(a, -b, step, cv::DECOMP_CHOLESKY)) return std::nullopt;
    cx += step[0];
    cy += step[1];
    r += step[2];
    if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) < 1e-4) break;
  }
  if (std::abs(r - o.radius_px) > o.radius_tolerance_px + 1.0) return std::nullopt;
  // A real circle's edge fits it tightly; a round-ish blob's does not.
  double residual = 0;
  for (const Edge* e : support)
    residual += std::abs(std::hypot(e->x - cx, e->y - cy) - r);
  residual /= static_cast<double>(support.size());
  if (residual > o.max_fit_residual_px) return std::nullopt;
  // Confidence: the fraction of 64 sectors of the circumference with support.
  std::vector<bool> covered(64, false);
  for (const Edge* e : support) {
    const double a = std::atan2(e->y - cy, e->x - cx) + std::numbers::pi;
    covered[std::min(63, static_cast<int>(a / (2 * std::numbers::pi) * 64))] = true;
  }
  CircleDetection det;
  det.centre_px = {cx + area.x, cy + area.y};  // edges are in the padded window
  det.radius_px = r;
  det.support = static_cast<int>(support.size());
  det.fit_residual_px = residual;
  det.confidence =
      static_cast<double>(std::count(covered.begin(), covered.end(), true)) / 64.0;
  if (det.confidence < o.min_confidence) return std::nullopt;
  return det;
}

}  // namespace topocover
