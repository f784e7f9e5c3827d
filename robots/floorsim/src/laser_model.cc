#include "topocover/floorsim/laser_model.h"

#include <boost/random/normal_distribution.hpp>
#include <boost/random/taus88.hpp>
#include <fmt/format.h>

#include <cmath>

namespace topocover::floorsim {
namespace {

// A fan's beams run from edge to edge; a full circle's stop a step short of the first.
int BeamCount(const LaserOptions& o) {
  const int steps = static_cast<int>(std::floor(o.fov_deg / o.resolution_deg + 1e-9));
  return o.fov_deg >= 360 ? steps : steps + 1;
}

}  // namespace

bool LaserOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error) *error = "laser: " + why;
    return false;
  };
  if (!(fov_deg > 0 && fov_deg <= 360))
    return fail("the field of view must be in (0, 360] degrees");
  if (!(resolution_deg >= 0.01 && resolution_deg <= fov_deg))
    return fail("the resolution must be between 0.01 degrees and the field of view");
  // The controller's belief lays out a field's cells to its range: 80 m (the LMS 200's
  // centimetre mode) at most (30 m takes 2.5 s for 361 beams).
  if (!(max_range_mm > 0 && max_range_mm <= 80000))
    return fail("the range must be in (0, 80000] mm");
  if (!(sigma_mm >= 0 && sigma_mm <= 1000))
    return fail("the noise must be in [0, 1000] mm");
  if (!(quantum_mm >= 0 && quantum_mm <= 1000))
    return fail("the quantum must be in [0, 1000] mm");
  return true;
}

LaserModel::LaserModel(const LaserOptions& o)
    : options_(o), fan_(DegToRad(o.resolution_deg), BeamCount(o)) {
  const int n = fan_.count();
  for (int k = 0; k < n; ++k) {
    specs_.push_back({WrapAngle(DegToRad(-0.5 * o.fov_deg + k * o.resolution_deg)),
                      DegToRad(0.5 * o.resolution_deg), o.max_range_mm, 0.0});
  }
}

void LaserModel::Scan(const FloorWorld& world, const Pose2d& pose,
                      std::vector<double>* distances) const {
  fan_.Cast(world, {pose.x, pose.y}, pose.theta + DegToRad(-0.5 * options_.fov_deg),
            options_.max_range_mm, distances);
}

void LaserModel::Read(const FloorWorld& world, const Pose2d& pose, std::mt19937_64& rng,
                      std::vector<RangeReading>* readings) const {
  thread_local std::vector<double> d;
  Scan(world, pose, &d);
  readings->resize(d.size());
  // A scan draws hundreds of values: Boost's ziggurat on a Tausworthe generator seeded
  // from the robot's own engine once a scan (the same seed, the same scans).
  boost::random::normal_distribution<double> noise(0.0, options_.sigma_mm);
  const double per_quantum = options_.quantum_mm > 0 ? 1.0 / options_.quantum_mm : 0.0;
  boost::random::taus88 fast(static_cast<std::uint32_t>(rng() >> 32) | 0x100u);
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (!std::isfinite(d[k])) {
      (*readings)[k].distance.reset();
      continue;
    }
    double r = std::max(0.0, d[k] + (options_.sigma_mm > 0 ? noise(fast) : 0.0));
    // To the nearest step (r >= 0: truncating r / q + 1/2 rounds it, inline).
    if (options_.quantum_mm > 0)
      r = options_.quantum_mm *
          static_cast<double>(static_cast<long long>(r * per_quantum + 0.5));
    if (r > options_.max_range_mm)
      (*readings)[k].distance.reset();
    else
      (*readings)[k].distance = r;
  }
}

}  // namespace topocover::floorsim
