#include "topocover/floorsim/fan_caster.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace topocover::floorsim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// atan2 within 2e-5 rad (a minimax polynomial for atan on [0, 1], the octant
// restored): it only picks which rays may meet a surface, each then met exactly.
inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  if (hi == 0) return 0;
  const double z = lo / hi, z2 = z * z;
  double a = z * (0.99997726 +
                  z2 * (-0.33262347 +
                        z2 * (0.19354346 + z2 * (-0.11643287 +
                                                 z2 * (0.05265332 + z2 * -0.01172120)))));
  if (ay > ax) a = std::numbers::pi / 2 - a;
  if (x < 0) a = std::numbers::pi - a;
  return y < 0 ? -a : a;
}

// The squared distance from the origin to the segment a-b (relative to it).
double SquaredDistanceToSegment(double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
  const double t = len2 > 0 ? std::clamp(-(ax * ex + ay * ey) / len2, 0.0, 1.0) : 0.0;
  const double px = ax + t * ex, py = ay + t * ey;
  return px * px + py * py;
}

// `a` brought into [0, 2 pi).
double Positive(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

}  // namespace

FanCaster::FanCaster(double step_rad, int count) : step_(step_rad), count_(count) {
  cos_.resize(static_cast<std::size_t>(count));
  sin_.resize(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    cos_[static_cast<std::size_t>(k)] = std::cos(k * step_rad);
    sin_[static_cast<std::size_t>(k)] = std::sin(k * step_rad);
  }
}

template <typename Hit>
void FanCaster::ForRaysInArc(double start, double length, Hit hit) const {
  // A ray's direction is k * step in [0, 2 pi); the arc may run past 2 pi, so it is
  // looked at once as it is and once a turn back.
  constexpr double kSlack = 1e-12;
  for (double lo : {start, start - kTwoPi}) {
    const double hi = lo + length;
    const int k0 = std::max(0, static_cast<int>(std::ceil((lo - kSlack) / step_)));
    const int k1 =
        std::min(count_ - 1, static_cast<int>(std::floor((hi + kSlack) / step_)));
    for (int k = k0; k <= k1; ++k) hit(k);
  }
}

void FanCaster::Cast(const FloorWorld& world, const Point2d& o, double first,
                     double max_range, std::vector<double>* out,
                     std::vector<int>* surfaces) const {
  std::vector<double>& d = *out;
  d.assign(static_cast<std::size_t>(count_), std::numeric_limits<double>::infinity());
  if (surfaces) surfaces->assign(static_cast<std::size_t>(count_), -1);
  const double c0 = std::cos(first), s0 = std::sin(first);
  // An angle from atan2, in [-pi, pi], relative to the first ray, in [0, 2 pi): one
  // wrap of `first` here, at most two additions per angle below (no fmod).
  const double first_wrapped = Positive(first);
  auto relative = [first_wrapped](double a) {
    a -= first_wrapped;
    while (a < 0) a += kTwoPi;
    return a >= kTwoPi ? a - kTwoPi : a;
  };
  // The rays' directions: the first ray's turned by k * step.
  thread_local std::vector<double> dxs, dys;
  dxs.resize(static_cast<std::size_t>(count_));
  dys.resize(static_cast<std::size_t>(count_));
  for (std::size_t i = 0; i < static_cast<std::size_t>(count_); ++i) {
    dxs[i] = c0 * cos_[i] - s0 * sin_[i];
    dys[i] = s0 * cos_[i] + c0 * sin_[i];
  }
  auto dir = [&](int k, double* dx, double* dy) {
    *dx = dxs[static_cast<std::size_t>(k)];
    *dy = dys[static_cast<std::size_t>(k)];
  };
  // An arc widened by this much on each side holds every ray FastAtan2 may misplace.
  constexpr double kAngleSlack = 1e-4;
  const double range2 = max_range * max_range;
  // The walls within range, nearest first: a ray that has met a wall nearer than the
  // next one's nearest point is done with it, so near walls met first spare the tests
  // of the far ones they hide.
  // Each key: the nearest distance as a float's bits (ordered as the floats are, for
  // positive ones) above the wall's index.
  thread_local std::vector<std::uint64_t> order;
  order.clear();
  for (std::size_t w = 0; w < world.walls.size(); ++w) {
    const Segment& s = world.walls[w];
    const double d2 =
        SquaredDistanceToSegment(s.a.x - o.x, s.a.y - o.y, s.b.x - o.x, s.b.y - o.y);
    if (d2 > range2) continue;
    const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(std::sqrt(d2)));
    order.push_back(static_cast<std::uint64_t>(bits) << 32 | w);
  }
  // (Worth its sort for a scan; a narrow fan of a few rays meets few walls at all.)
  if (count_ >= 64) std::sort(order.begin(), order.end());
  for (const std::uint64_t key : order) {
    const auto w = static_cast<std::size_t>(key & 0xffffffffu);
    const Segment& s = world.walls[w];
    const double ax = s.a.x - o.x, ay = s.a.y - o.y, bx = s.b.x - o.x, by = s.b.y - o.y;
    // A lower bound on any ray's distance to the wall (the float's rounding allowed for).
    const double nearest =
        static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(key >> 32))) *
        (1 - 1e-6);
    const double cross = ax * by - ay * bx;  // > 0: a to b runs counter-clockwise
    if (std::abs(cross) < 1e-12) {
      // Seen edge-on: no ray meets it but along it. Through the origin (the origin on
      // the surface, as CastRay has it): every ray meets it at once.
      if (ax * bx + ay * by <= 0) {
        for (std::size_t k = 0; k < d.size(); ++k) {
          d[k] = 0;
          if (surfaces) (*surfaces)[k] = static_cast<int>(w);
        }
      }
      continue;
    }
    const double alpha_a = relative(FastAtan2(ay, ax));
    const double alpha_b = relative(FastAtan2(by, bx));
    double start = (cross > 0 ? alpha_a : alpha_b) - kAngleSlack;
    if (start < 0) start += kTwoPi;
    double length = (cross > 0 ? alpha_b : alpha_a) - (cross > 0 ? alpha_a : alpha_b);
    if (length < 0) length += kTwoPi;
    length = std::min(length + 2 * kAngleSlack, std::numbers::pi + 2 * kAngleSlack);
    // A ray meets the segment at t = (a x e) / (d x e), e = b - a, where
    // u = (a x d) / (d x e) lies in [0, 1]; the first numerator is the segment's own.
    const double ex = bx - ax, ey = by - ay;
    const double num = ax * ey - ay * ex;
    ForRaysInArc(start, length, [&](int k) {
      if (d[static_cast<std::size_t>(k)] <= nearest) return;  // met something nearer
      double dx, dy;
      dir(k, &dx, &dy);
      const double den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) return;
      const double u_num = ax * dy - ay * dx;
      double& best = d[static_cast<std::size_t>(k)];
      // 0 <= u <= 1 and 0 <= t < best, without dividing: den's sign taken into account.
      if (den > 0 ? (u_num >= -1e-9 * den && u_num <= den * (1 + 1e-9) && num >= 0 &&
                     num < best * den)
                  : (u_num <= -1e-9 * den && u_num >= den * (1 + 1e-9) && num <= 0 &&
                     num > best * den)) {
        best = num / den;
        if (surfaces) (*surfaces)[static_cast<std::size_t>(k)] = static_cast<int>(w);
      }
    });
  }
  for (std::size_t j = 0; j < world.discs.size(); ++j) {
    const Disc& disc = world.discs[j];
    const double fx = disc.centre.x - o.x, fy = disc.centre.y - o.y;
    const double dist = std::hypot(fx, fy);
    if (dist <= disc.radius || dist - disc.radius > max_range) continue;
    const double half = std::asin(disc.radius / dist) + kAngleSlack;
    double start = relative(FastAtan2(fy, fx)) - half;
    if (start < 0) start += kTwoPi;
    ForRaysInArc(start, 2 * half, [&](int k) {
      double dx, dy;
      dir(k, &dx, &dy);
      const double b = fx * dx + fy * dy;
      const double q = b * b - (dist * dist - disc.radius * disc.radius);
      if (q < 0) return;
      const double t = b - std::sqrt(q);
      if (t >= 0 && t < d[static_cast<std::size_t>(k)]) {
        d[static_cast<std::size_t>(k)] = t;
        if (surfaces)
          (*surfaces)[static_cast<std::size_t>(k)] =
              static_cast<int>(world.walls.size() + j);
      }
    });
  }
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (d[k] <= max_range) continue;
    d[k] = std::numeric_limits<double>::infinity();
    if (surfaces) (*surfaces)[k] = -1;
  }
}

}  // namespace topocover::floorsim
