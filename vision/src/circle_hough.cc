#include "topocover/vision/circle_hough.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace topocover {
namespace {

struct Edge {
  double x, y;    // sub-pixel edge position
  double gx, gy;  // unit gradient
};

// Edge points of the gradients (Sobel 3 x 3, 16-bit) within `roi`: local maxima of
// the gradient magnitude along the gradient direction, located to sub-pixel by a
// parabola through three samples. `threshold` is on the Sobel magnitude.
std::vector<Edge> Edges(const cv::Mat& gx, const cv::Mat& gy, cv::Rect roi,
                        double threshold) {
  // The squared magnitude in integers, one pass the compiler vectorises; square
  // roots only where a pixel passes the threshold and for the samples around it.
  // Each row's largest value too, so rows without an edge are skipped.
  cv::Mat mag2(gx.size(), CV_32S);
  std::vector<int> row_max(static_cast<std::size_t>(gx.rows));
  const int cols = gx.cols;  // a local, so the stores below cannot alias it
  for (int y = 0; y < gx.rows; ++y) {
    const short* __restrict dx = gx.ptr<short>(y);
    const short* __restrict dy = gy.ptr<short>(y);
    int* __restrict m = mag2.ptr<int>(y);
    int top = 0;
    for (int x = 0; x < cols; ++x) {
      m[x] = dx[x] * dx[x] + dy[x] * dy[x];
      top = std::max(top, m[x]);
    }
    row_max[static_cast<std::size_t>(y)] = top;
  }
  std::vector<Edge> edges;
  auto sample = [&](double x, double y) {
    const int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
    if (xi < 0 || yi < 0 || xi + 1 >= mag2.cols || yi + 1 >= mag2.rows) return 0.0;
    const double ax = x - xi, ay = y - yi;
    const int* r0 = mag2.ptr<int>(yi);
    const int* r1 = mag2.ptr<int>(yi + 1);
    return (1 - ay) * ((1 - ax) * std::sqrt(r0[xi]) + ax * std::sqrt(r0[xi + 1])) +
           ay * ((1 - ax) * std::sqrt(r1[xi]) + ax * std::sqrt(r1[xi + 1]));
  };
  const double t = std::max(0.0, threshold);
  const int t2 = static_cast<int>(std::ceil(t * t));
  for (int y = std::max(roi.y, 1); y < std::min(roi.y + roi.height, mag2.rows - 1); ++y) {
    if (row_max[static_cast<std::size_t>(y)] < t2) continue;
    const int* m = mag2.ptr<int>(y);
    const short* dx = gx.ptr<short>(y);
    const short* dy = gy.ptr<short>(y);
    const int x1 = std::min(roi.x + roi.width, mag2.cols - 1);
    for (int x = std::max(roi.x, 1); x < x1; ++x) {
      if (m[x] < t2 || m[x] == 0) continue;
      const double g = std::sqrt(m[x]);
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

// The accumulator's peak after smoothing with a 5 x 5 Gaussian (sigma 1 cell),
// evaluated only at and around the cells with at least a quarter of the largest
// count (elsewhere the smoothed value cannot be the largest); nullopt without votes.
std::optional<cv::Point> SmoothedPeak(const cv::Mat& acc, const std::vector<int>& voted) {
  float top = 0;
  for (int i : voted) top = std::max(top, acc.ptr<float>()[i]);
  if (top <= 0) return std::nullopt;
  static constexpr float kW[5] = {0.1353f, 0.6065f, 1.0f, 0.6065f, 0.1353f};
  auto smoothed = [&](int x, int y) {
    float sum = 0;
    for (int j = -2; j <= 2; ++j) {
      if (y + j < 0 || y + j >= acc.rows) continue;
      const float* row = acc.ptr<float>(y + j);
      for (int i = -2; i <= 2; ++i) {
        if (x + i < 0 || x + i >= acc.cols) continue;
        sum += kW[j + 2] * kW[i + 2] * row[x + i];
      }
    }
    return sum;
  };
  float best = -1;
  cv::Point peak;
  std::vector<std::uint8_t> seen(acc.total(), 0);  // `voted` repeats cells
  for (int i : voted) {
    if (seen[i] || acc.ptr<float>()[i] < 0.25f * top) continue;
    seen[i] = 1;
    const int x0 = i % acc.cols, y0 = i / acc.cols;
    for (int y = std::max(0, y0 - 1); y <= std::min(acc.rows - 1, y0 + 1); ++y) {
      for (int x = std::max(0, x0 - 1); x <= std::min(acc.cols - 1, x0 + 1); ++x) {
        const float v = smoothed(x, y);
        if (v > best || (v == best && (y < peak.y || (y == peak.y && x < peak.x)))) {
          best = v;
          peak = {x, y};
        }
      }
    }
  }
  return peak;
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
  cv::Mat gx, gy;
  cv::spatialGradient(image(area), gx, gy, 3);
  // Sobel 3 x 3 has gain 8 over a unit step: the threshold in grey levels is scaled
  // up rather than the gradients down (edge positions and directions do not change).
  const std::vector<Edge> edges =
      Edges(gx, gy, cv::Rect(0, 0, area.width, area.height), 8.0 * o.edge_threshold);
  if (edges.empty()) return std::nullopt;

  // Votes, both ways along the gradient (the robot may be darker or lighter than the
  // floor), for radii across the tolerance; the accumulator is the window.
  cv::Mat acc = cv::Mat::zeros(window.height, window.width, CV_32F);
  std::vector<int> voted;  // indices of the cells voted for (with repeats)
  voted.reserve(edges.size() * 8);
  const double wx = window.x - area.x, wy = window.y - area.y;
  const int steps = std::max(1, static_cast<int>(std::ceil(2 * o.radius_tolerance_px)));
  float* cells = acc.ptr<float>();
  for (const Edge& e : edges) {
    for (int s = 0; s <= steps; ++s) {
      const double r =
          o.radius_px - o.radius_tolerance_px + 2 * o.radius_tolerance_px * s / steps;
      for (int sign : {-1, 1}) {
        // floor(v + 0.5), for v >= -1.5, by truncation after adding 1.5 (std::lround
        // is a library call; this is one instruction); below that it is out anyway.
        const int cx = static_cast<int>(e.x + sign * r * e.gx - wx + 1.5) - 1;
        const int cy = static_cast<int>(e.y + sign * r * e.gy - wy + 1.5) - 1;
        if (cx >= 0 && cy >= 0 && cx < acc.cols && cy < acc.rows) {
          cells[cy * acc.cols + cx] += 1.0f;
          voted.push_back(cy * acc.cols + cx);
        }
      }
    }
  }
  const std::optional<cv::Point> found = SmoothedPeak(acc, voted);
  if (!found) return std::nullopt;
  const cv::Point peak = *found;

  // Refine: the edge points near the peak's circle whose gradient is radial, then a
  // geometric least-squares circle fit (Gauss-Newton on centre and radius).
  double cx = peak.x + wx, cy = peak.y + wy, r = o.radius_px;
  // The candidates: edge points that can be within 2 px of a circle the fit can
  // reach (centre within 3 px of the peak, radius within the tolerance + 1).
  std::vector<const Edge*> near, support;
  {
    const double lo = std::max(0.0, r - o.radius_tolerance_px - 6.0),
                 hi = r + o.radius_tolerance_px + 6.0;
    for (const Edge& e : edges) {
      const double dx = e.x - cx, dy = e.y - cy, d2 = dx * dx + dy * dy;
      if (d2 >= lo * lo && d2 <= hi * hi) near.push_back(&e);
    }
  }
  for (int it = 0; it < 10; ++it) {
    support.clear();
    for (const Edge* e : near) {
      const double dx = e->x - cx, dy = e->y - cy, d = std::sqrt(dx * dx + dy * dy);
      if (d < 1e-9 || std::abs(d - r) > 2.0) continue;
      if (std::abs(dx * e->gx + dy * e->gy) / d < 0.8) continue;  // not radial
      support.push_back(e);
    }
    if (support.size() < 8) return std::nullopt;
    // Normal equations of the linearised distances d_i - r.
    cv::Matx33d a = cv::Matx33d::zeros();
    cv::Vec3d b(0, 0, 0);
    for (const Edge* e : support) {
      const double dx = e->x - cx, dy = e->y - cy, d = std::sqrt(dx * dx + dy * dy);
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
    const double ox = cx - peak.x - wx, oy = cy - peak.y - wy;
    if (ox * ox + oy * oy > 9.0)
      return std::nullopt;  // wandered off: not this peak's circle
  }
  if (std::abs(r - o.radius_px) > o.radius_tolerance_px + 1.0) return std::nullopt;
  // A real circle's edge fits it tightly; a round-ish blob's does not.
  double residual = 0;
  for (const Edge* e : support)
    residual +=
        std::abs(std::sqrt((e->x - cx) * (e->x - cx) + (e->y - cy) * (e->y - cy)) - r);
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
