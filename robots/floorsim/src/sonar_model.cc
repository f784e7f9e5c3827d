#include "topocover/floorsim/sonar_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace topocover::floorsim {

bool SonarOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error) *error = "sonar: " + why;
    return false;
  };
  if (count < 1 || count > 64) return fail("the ring must hold 1 to 64 transducers");
  if (!(ring_radius_mm >= 0 && ring_radius_mm <= 1000))
    return fail("the ring radius must be in [0, 1000] mm");
  if (!(cone_deg > 0 && cone_deg <= 120))
    return fail("the cone must be in (0, 120] degrees");
  if (!(min_range_mm >= 0 && min_range_mm < max_range_mm && max_range_mm <= 15000))
    return fail("the ranges must satisfy 0 <= min < max <= 15000 mm");
  if (!(critical_angle_deg >= 0 && critical_angle_deg <= 90))
    return fail("the critical angle must be in [0, 90] degrees");
  if (!(noise_fraction >= 0 && noise_fraction <= 1))
    return fail("the noise fraction must be in [0, 1]");
  if (rays_per_cone < 1 || rays_per_cone > 1001)
    return fail("a cone must be sampled by 1 to 1001 rays");
  return true;
}

SonarModel::SonarModel(const SonarOptions& o)
    : options_(o),
      fan_(o.rays_per_cone > 1 ? DegToRad(o.cone_deg) / (o.rays_per_cone - 1) : 1.0,
           o.rays_per_cone) {
  for (int k = 0; k < o.count; ++k) {
    const double bearing = WrapAngle(2 * std::numbers::pi * k / o.count);
    specs_.push_back({bearing, DegToRad(0.5 * o.cone_deg),
                      o.ring_radius_mm + o.max_range_mm,
                      o.ring_radius_mm * std::sin(bearing)});
  }
}

std::optional<double> SonarModel::Echo(const FloorWorld& world, const Pose2d& pose,
                                       int k) const {
  const RangeSensorSpec& spec = specs_[static_cast<std::size_t>(k)];
  const Pose2d at = MountedPose(
      pose, {options_.ring_radius_mm * std::cos(spec.bearing_rad),
             options_.ring_radius_mm * std::sin(spec.bearing_rad), spec.bearing_rad});
  const double critical = DegToRad(options_.critical_angle_deg);
  const int n = options_.rays_per_cone;
  const double first_ray = n == 1 ? at.theta : at.theta - spec.half_width_rad;
  thread_local std::vector<double> t;
  thread_local std::vector<int> surface;
  fan_.Cast(world, {at.x, at.y}, first_ray, options_.max_range_mm, &t, &surface);
  double first = std::numeric_limits<double>::infinity();
  for (int q = 0; q < n; ++q) {
    const auto i = static_cast<std::size_t>(q);
    if (surface[i] < 0) continue;
    const double a = first_ray + q * fan_.step_rad();
    const double dx = std::cos(a), dy = std::sin(a);
    const RayHit hit{t[i], SurfaceNormal(world, surface[i],
                                         {at.x + t[i] * dx, at.y + t[i] * dy}, {dx, dy})};
    if (IncidenceAngle(hit, a) <= critical) {
      first = std::min(first, hit.distance);
      continue;
    }
    if (!options_.multipath) continue;
    // Glanced off: the mirrored ray, from just off the surface.
    const double dn = dx * hit.normal.x + dy * hit.normal.y;
    const double rx = dx - 2 * dn * hit.normal.x, ry = dy - 2 * dn * hit.normal.y;
    const double ra = std::atan2(ry, rx);
    const Point2d from{at.x + hit.distance * dx + 1e-6 * hit.normal.x,
                       at.y + hit.distance * dy + 1e-6 * hit.normal.y};
    const std::optional<RayHit> second =
        CastRay(world, from, ra, options_.max_range_mm - hit.distance);
    if (second && IncidenceAngle(*second, ra) <= critical)
      first = std::min(first, hit.distance + second->distance);
  }
  if (!std::isfinite(first)) return std::nullopt;
  return first;
}

void SonarModel::Read(const FloorWorld& world, const Pose2d& pose, std::mt19937_64& rng,
                      std::vector<RangeReading>* readings) const {
  readings->resize(specs_.size());
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int k = 0; k < options_.count; ++k) {
    RangeReading& r = (*readings)[static_cast<std::size_t>(k)];
    const std::optional<double> echo = Echo(world, pose, k);
    if (!echo) {
      r.distance.reset();
      continue;
    }
    double d = *echo * (1.0 + options_.noise_fraction * noise(rng));
    d = std::max(d, options_.min_range_mm);
    if (d > options_.max_range_mm) {
      r.distance.reset();
      continue;
    }
    r.distance = options_.ring_radius_mm + d;
  }
}

}  // namespace topocover::floorsim
