#include "topocover/vision/circle_hough.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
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

// Buffers kept from call to call (per thread): a tracker calls the detector on
// windows of about the same size every frame, and fresh allocations of these sizes
// cost page faults each time.
struct Scratch {
  cv::Mat gx, gy, rx, ry, change, fx, fy, mag;  // grown as needed, used as views
  std::vector<float> acc;                       // the accumulator, continuous
  std::vector<Edge> edges;
  std::vector<int> voted;
  std::vector<std::uint8_t> seen;
};
Scratch& ThreadScratch() {
  thread_local Scratch s;
  return s;
}
// A rows x cols view of `buffer` of `type`, growing the buffer when it is smaller;
// OpenCV functions writing to a view of the right size and type write in place.
cv::Mat View(cv::Mat& buffer, int rows, int cols, int type) {
  if (buffer.type() != type || buffer.rows < rows || buffer.cols < cols) {
    buffer.create(std::max(rows, buffer.type() == type ? buffer.rows : 0),
                  std::max(cols, buffer.type() == type ? buffer.cols : 0), type);
  }
  return buffer(cv::Rect(0, 0, cols, rows));
}

// The bilinear interpolation of a one-channel image of T at (x, y), both at least 0
// and at most a pixel short of the last row and column.
template <typename T>
double Bilinear(const cv::Mat& image, double x, double y) {
  const int xi = static_cast<int>(x), yi = static_cast<int>(y);
  const double ax = x - xi, ay = y - yi;
  const T* r0 = image.ptr<T>(yi);
  const T* r1 = image.ptr<T>(yi + 1);
  return (1 - ay) * ((1 - ax) * r0[xi] + ax * r0[xi + 1]) +
         ay * ((1 - ax) * r1[xi] + ax * r1[xi + 1]);
}

// The outline fitted: a circle (cx, cy, r) and, for a tall robot, its base's circle
// centred d from it with a radius dr less.
struct Outline {
  double cx, cy, r;
  cv::Vec2d d{0, 0};
  double dr = 0;
};

// An edge point in the fit, and which circle of the outline it is fitted to.
struct Fitted {
  const Edge* e;
  bool base = false;
};

// The length of (x, y): the fit's inner loops' (Norm guards against overflow at
// a cost these pixel distances do not need).
inline double Norm(double x, double y) { return std::sqrt(x * x + y * y); }

// Where an edge point lies from the centre of its circle, and that circle's radius.
cv::Vec3d FromItsCircle(const Fitted& f, const Outline& c) {
  return f.base ? cv::Vec3d(f.e->x - c.cx - c.d[0], f.e->y - c.cy - c.d[1], c.r - c.dr)
                : cv::Vec3d(f.e->x - c.cx, f.e->y - c.cy, c.r);
}

// The fit's normal equations at `c` over the support: J^T J and J^T res of the
// distances' residuals d_i - r_i, and their sum of squares.
struct Normal {
  cv::Matx33d a = cv::Matx33d::zeros();
  cv::Vec3d b{0, 0, 0};
  double squares = 0;
};
Normal NormalEquations(const std::vector<Fitted>& support, const Outline& c) {
  Normal n;
  for (const Fitted& f : support) {
    const cv::Vec3d v = FromItsCircle(f, c);
    const double d = Norm(v[0], v[1]);
    const cv::Vec3d j(-v[0] / d, -v[1] / d, -1.0);
    const double res = d - v[2];
    n.a += j * j.t();
    n.b += j * res;
    n.squares += res * res;
  }
  return n;
}

// Edge points of the gradients (Sobel 3 x 3, 16-bit) within `roi`: local maxima of
// the gradient magnitude along the gradient direction, located to sub-pixel by a
// parabola through three samples. `threshold` is on the Sobel magnitude. With a
// gate's gradients (gate_x, gate_y; empty: none), a point where the gate's
// magnitude is below the threshold is left out. With the image whose gradients
// these are (`levels`, 16-bit; empty: none), a point whose edge is wider than
// `max_width` pixels (the step across 3 px either side over the gradient's peak) is
// left out: a soft rim, not an outline.
void Edges(const cv::Mat& gx, const cv::Mat& gy, const cv::Mat& gate_x,
           const cv::Mat& gate_y, const cv::Mat& levels, double max_width, cv::Rect roi,
           double threshold, Scratch* scratch) {
  // The magnitude through OpenCV's vectorised kernels (dispatched to the CPU's
  // widest instructions at run time).
  cv::Mat fx = View(scratch->fx, gx.rows, gx.cols, CV_32F),
          fy = View(scratch->fy, gx.rows, gx.cols, CV_32F),
          mag = View(scratch->mag, gx.rows, gx.cols, CV_32F);
  gx.convertTo(fx, CV_32F);
  gy.convertTo(fy, CV_32F);
  cv::magnitude(fx, fy, mag);
  std::vector<Edge>& edges = scratch->edges;
  edges.clear();
  // The magnitude between pixels, 0 outside (candidates are at least a pixel inside
  // and step a pixel at most); the levels clamped to the image.
  auto sample = [&](double x, double y) {
    if (x < 0 || y < 0 || x + 1 >= mag.cols || y + 1 >= mag.rows) return 0.0;
    return Bilinear<float>(mag, x, y);
  };
  auto level = [&](double x, double y) {
    return Bilinear<short>(levels, std::clamp(x, 0.0, levels.cols - 1.001),
                           std::clamp(y, 0.0, levels.rows - 1.001));
  };
  const float t = static_cast<float>(std::max(0.0, threshold));
  for (int y = std::max(roi.y, 1); y < std::min(roi.y + roi.height, mag.rows - 1); ++y) {
    const float* m = mag.ptr<float>(y);
    const short* dx = gx.ptr<short>(y);
    const short* dy = gy.ptr<short>(y);
    const short* ex = gate_x.empty() ? nullptr : gate_x.ptr<short>(y);
    const short* ey = gate_y.empty() ? nullptr : gate_y.ptr<short>(y);
    const int x1 = std::min(roi.x + roi.width, mag.cols - 1);
    for (int x = std::max(roi.x, 1); x < x1; ++x) {
      if (m[x] < t || m[x] == 0) continue;
      if (ex) {
        const float cx = ex[x], cy = ey[x];
        if (cx * cx + cy * cy < t * t) continue;  // no edge in the gate
      }
      const double g = m[x], inv = 1.0 / g;
      const double ux = dx[x] * inv, uy = dy[x] * inv;
      const double before = sample(x - ux, y - uy), after = sample(x + ux, y + uy);
      if (g < before || g <= after) continue;  // not the ridge
      const double denom = before - 2.0 * g + after;
      const double offset = denom < 0 ? 0.5 * (before - after) / denom : 0.0;
      const double ex_ = x + offset * ux, ey_ = y + offset * uy;
      if (!levels.empty()) {
        // Sobel 3 x 3 has gain 8: g / 8 is the peak's grey levels per pixel.
        const double step =
            level(ex_ + 3 * ux, ey_ + 3 * uy) - level(ex_ - 3 * ux, ey_ - 3 * uy);
        if (std::abs(step) > max_width * g / 8.0) continue;  // a soft rim
      }
      edges.push_back({ex_, ey_, ux, uy});
    }
  }
}

// The accumulator's peak after smoothing with a 5 x 5 Gaussian (sigma 1 cell),
// evaluated only at and around the cells with at least a quarter of the largest
// count (elsewhere the smoothed value cannot be the largest); nullopt without votes.
std::optional<cv::Point> SmoothedPeak(const cv::Mat& acc, const std::vector<int>& voted,
                                      std::vector<std::uint8_t>* seen_buffer) {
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
  std::vector<std::uint8_t>& seen = *seen_buffer;  // `voted` repeats cells
  seen.assign(acc.total(), 0);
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
                                            const CircleHoughOptions& o, cv::Rect window,
                                            const cv::Mat* reference) {
  CV_Assert(image.type() == CV_8UC1);
  CV_Assert(!reference ||
            (reference->type() == CV_8UC1 && reference->size() == image.size()));
  const cv::Rect full(0, 0, image.cols, image.rows);
  window = window.area() > 0 ? (window & full) : full;
  if (window.area() == 0) return std::nullopt;
  // Gradients on the window grown by the radius, so edges of a circle centred at
  // the window's border still vote.
  const int pad = static_cast<int>(std::ceil(o.radius_px + o.radius_tolerance_px)) + 2;
  const cv::Rect area = cv::Rect(window.x - pad, window.y - pad, window.width + 2 * pad,
                                 window.height + 2 * pad) &
                        full;
  Scratch& scratch = ThreadScratch();
  cv::Mat gx = View(scratch.gx, area.height, area.width, CV_16S),
          gy = View(scratch.gy, area.height, area.width, CV_16S);
  cv::spatialGradient(image(area), gx, gy, 3);
  cv::Mat rx, ry, change;
  if (reference) {
    // The edges of the change from the reference (where the image differs from it),
    // located there, so that a static edge beside the circle's does not pull it;
    // gated by the image's own, so that an edge of the reference that the circle
    // hides is not one.
    rx = View(scratch.rx, area.height, area.width, CV_16S);
    ry = View(scratch.ry, area.height, area.width, CV_16S);
    cv::spatialGradient((*reference)(area), rx, ry, 3);
    cv::subtract(gx, rx, rx);
    cv::subtract(gy, ry, ry);
    if (o.max_edge_width_px > 0) {
      change = View(scratch.change, area.height, area.width, CV_16S);
      cv::subtract(image(area), (*reference)(area), change, cv::noArray(), CV_16S);
    }
  }
  // Sobel 3 x 3 has gain 8 over a unit step: the threshold in grey levels is scaled
  // up rather than the gradients down (edge positions and directions do not change).
  const cv::Rect all(0, 0, area.width, area.height);
  if (reference) {
    Edges(rx, ry, gx, gy, change, o.max_edge_width_px, all, 8.0 * o.edge_threshold,
          &scratch);
  } else {
    Edges(gx, gy, cv::Mat(), cv::Mat(), cv::Mat(), 0.0, all, 8.0 * o.edge_threshold,
          &scratch);
  }
  const std::vector<Edge>& edges = scratch.edges;
  if (edges.empty()) return std::nullopt;

  // Votes, both ways along the gradient (the robot may be darker or lighter than the
  // floor), for radii across the tolerance; the accumulator is the window.
  scratch.acc.assign(static_cast<std::size_t>(window.area()), 0.0f);
  cv::Mat acc(window.height, window.width, CV_32F, scratch.acc.data());
  std::vector<int>& voted = scratch.voted;  // cells voted for (with repeats)
  voted.clear();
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
  const std::optional<cv::Point> found = SmoothedPeak(acc, voted, &scratch.seen);
  if (!found) return std::nullopt;
  const cv::Point peak = *found;

  // Refine: the edge points near the peak's circle whose gradient is radial, then a
  // geometric least-squares fit (Gauss-Newton on centre and radius; a tall robot's
  // base moves with its top, its radius the same amount).
  Outline c{peak.x + wx, peak.y + wy, o.radius_px};
  const double offset = std::hypot(o.base_offset_px.x, o.base_offset_px.y);
  const bool tall = offset > 1e-9;
  if (tall) {
    c.d = {o.base_offset_px.x, o.base_offset_px.y};
    c.dr = o.base_radius_px > 0 ? o.radius_px - o.base_radius_px : 0.0;
  }
  const double sx = tall ? c.d[0] / offset : 0.0, sy = tall ? c.d[1] / offset : 0.0;
  // The candidates: edge points that can be within 2 px of an outline the fit can
  // reach (centre within 3 px of the peak, or 3 px and the offset for a tall
  // robot's, radius within the tolerance + 1).
  std::vector<const Edge*> near;
  std::vector<Fitted> support;
  {
    const double lo = std::max(0.0, c.r - o.radius_tolerance_px - 6.0 - offset),
                 hi = c.r + o.radius_tolerance_px + 6.0 + offset;
    for (const Edge& e : edges) {
      const double dx = e.x - c.cx, dy = e.y - c.cy, d2 = dx * dx + dy * dy;
      if (d2 >= lo * lo && d2 <= hi * hi) near.push_back(&e);
    }
  }
  // The circle an edge point is fitted to, or none: on a tall robot's near half,
  // the tangents between its top's circle and its base's, and its top's own edge
  // over its side (nearer the top's circle than the base's).
  auto place = [&](const Edge* e) -> std::optional<Fitted> {
    const double dx = e->x - c.cx, dy = e->y - c.cy;
    if (!tall || dx * sx + dy * sy <= 0) return Fitted{e};
    const double bx = dx - c.d[0], by = dy - c.d[1];
    if (bx * sx + by * sy < 0) return std::nullopt;
    if (std::abs(Norm(dx, dy) - c.r) < std::abs(Norm(bx, by) - (c.r - c.dr)))
      return std::nullopt;
    return Fitted{e, true};
  };
  // The support band: 2 px while the fit settles, then 1 px, so that edges beside
  // the circle (a shadow's rim, the mark) stop pulling it once it is close.
  for (int it = 0; it < 12; ++it) {
    const double band = it < 6 ? 2.0 : 1.0;
    support.clear();
    for (const Edge* e : near) {
      const std::optional<Fitted> f = place(e);
      if (!f) continue;
      const cv::Vec3d v = FromItsCircle(*f, c);
      const double d = Norm(v[0], v[1]);
      if (d < 1e-9 || std::abs(d - v[2]) > band) continue;
      if (std::abs(v[0] * e->gx + v[1] * e->gy) / d < 0.8) continue;  // not radial
      support.push_back(*f);
    }
    if (support.size() < 8) return std::nullopt;
    const Normal n = NormalEquations(support, c);
    cv::Vec3d step(0, 0, 0);
    if (o.hold_radius) {  // the radius held: the centre alone
      const cv::Matx22d a2(n.a(0, 0), n.a(0, 1), n.a(1, 0), n.a(1, 1));
      cv::Vec2d s2;
      if (!cv::solve(a2, cv::Vec2d(-n.b[0], -n.b[1]), s2, cv::DECOMP_CHOLESKY))
        return std::nullopt;
      step = {s2[0], s2[1], 0.0};
    } else if (!cv::solve(n.a, -n.b, step, cv::DECOMP_CHOLESKY)) {
      return std::nullopt;
    }
    c.cx += step[0];
    c.cy += step[1];
    c.r += step[2];
    if (it >= 6 && std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) < 1e-4)
      break;
    // Wandered off: not this peak's outline (a tall robot's votes for its top's
    // centre and its base's, and the peak may be the base's).
    if (std::hypot(c.cx - peak.x - wx, c.cy - peak.y - wy) > 3.0 + offset)
      return std::nullopt;
  }
  const double cx = c.cx, cy = c.cy, r = c.r;
  if (std::abs(r - o.radius_px) > o.radius_tolerance_px + 1.0) return std::nullopt;
  // A real circle's edge fits it tightly; a round-ish blob's does not.
  double residual = 0;
  for (const Fitted& f : support) {
    const cv::Vec3d v = FromItsCircle(f, c);
    residual += std::abs(Norm(v[0], v[1]) - v[2]);
  }
  residual /= static_cast<double>(support.size());
  if (residual > o.max_fit_residual_px) return std::nullopt;
  // Confidence: the fraction of the circumference's sectors with support (round
  // the circle each point is fitted to). A sector spans at least sqrt(2) px of arc
  // (the longest step between neighbouring edge pixels), so a whole outline fills
  // every one at any size (a small circle's has fewer edge pixels than 64); 64 from
  // a radius of 14.4 px up.
  const int sectors =
      2 * std::clamp(static_cast<int>(std::numbers::pi * r / std::numbers::sqrt2), 4, 32);
  std::vector<bool> covered(static_cast<std::size_t>(sectors), false);
  for (const Fitted& f : support) {
    const cv::Vec3d v = FromItsCircle(f, c);
    const double a = std::atan2(v[1], v[0]) + std::numbers::pi;
    covered[std::min(sectors - 1,
                     static_cast<int>(a / (2 * std::numbers::pi) * sectors))] = true;
  }
  CircleDetection det;
  det.centre_px = {cx + area.x, cy + area.y};  // edges are in the padded window
  det.radius_px = r;
  det.support = static_cast<int>(support.size());
  det.fit_residual_px = residual;
  det.confidence = static_cast<double>(std::count(covered.begin(), covered.end(), true)) /
                   static_cast<double>(sectors);
  if (det.confidence < o.min_confidence) return std::nullopt;
  // The centre's standard error: the fit's covariance, s^2 (J^T J)^-1 at the
  // solution with s^2 the residuals' variance, its larger axis.
  const Normal n = NormalEquations(support, c);
  const bool held = o.hold_radius;
  const double s2 =
      n.squares / std::max(1, static_cast<int>(support.size()) - (held ? 2 : 3));
  cv::Matx22d cov;
  if (held) {
    cov =
        cv::Matx22d(n.a(0, 0), n.a(0, 1), n.a(1, 0), n.a(1, 1)).inv(cv::DECOMP_CHOLESKY);
  } else {
    const cv::Matx33d inv = n.a.inv(cv::DECOMP_CHOLESKY);
    cov = cv::Matx22d(inv(0, 0), inv(0, 1), inv(1, 0), inv(1, 1));
  }
  // The larger eigenvalue of the 2 x 2 covariance.
  const double tr = cov(0, 0) + cov(1, 1),
               det2 = cov(0, 0) * cov(1, 1) - cov(0, 1) * cov(1, 0);
  const double big = 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det2));
  det.centre_sigma_px = std::sqrt(std::max(0.0, s2 * big));
  return det;
}

}  // namespace topocover
