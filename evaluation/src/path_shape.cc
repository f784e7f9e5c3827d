#include "topocover/evaluation/path_shape.h"

#include <cmath>

namespace topocover {
namespace {

// `n` points at equal arc-length steps along `p` (its first and last included).
std::optional<std::vector<Point2d>> Resample(const std::vector<Point2d>& p, int n) {
  std::vector<double> s{0.0};
  for (std::size_t k = 1; k < p.size(); ++k)
    s.push_back(s.back() + Distance(p[k - 1], p[k]));
  if (p.size() < 2 || !(s.back() > 0)) return std::nullopt;
  std::vector<Point2d> out;
  std::size_t seg = 1;
  for (int k = 0; k < n; ++k) {
    const double at = s.back() * k / (n - 1);
    while (seg + 1 < s.size() && s[seg] < at) ++seg;
    const double len = s[seg] - s[seg - 1];
    const double t = len > 0 ? (at - s[seg - 1]) / len : 0.0;
    out.push_back({p[seg - 1].x + t * (p[seg].x - p[seg - 1].x),
                   p[seg - 1].y + t * (p[seg].y - p[seg - 1].y)});
  }
  return out;
}

}  // namespace

std::optional<double> AlignedPathRms(const std::vector<Point2d>& a,
                                     const std::vector<Point2d>& b, int samples) {
  const auto ra = Resample(a, samples), rb = Resample(b, samples);
  if (!ra || !rb) return std::nullopt;
  Point2d ca{0, 0}, cb{0, 0};
  for (int k = 0; k < samples; ++k) {
    ca = {ca.x + (*ra)[k].x / samples, ca.y + (*ra)[k].y / samples};
    cb = {cb.x + (*rb)[k].x / samples, cb.y + (*rb)[k].y / samples};
  }
  // The rotation taking b onto a (2D Kabsch: the angle of the cross-covariance).
  double sxx = 0, sxy = 0;
  for (int k = 0; k < samples; ++k) {
    const double ax = (*ra)[k].x - ca.x, ay = (*ra)[k].y - ca.y;
    const double bx = (*rb)[k].x - cb.x, by = (*rb)[k].y - cb.y;
    sxx += bx * ax + by * ay;
    sxy += bx * ay - by * ax;
  }
  const double th = std::atan2(sxy, sxx), c = std::cos(th), s = std::sin(th);
  double sum = 0;
  for (int k = 0; k < samples; ++k) {
    const double bx = (*rb)[k].x - cb.x, by = (*rb)[k].y - cb.y;
    const double dx = c * bx - s * by - ((*ra)[k].x - ca.x);
    const double dy = s * bx + c * by - ((*ra)[k].y - ca.y);
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum / samples);
}

}  // namespace topocover
