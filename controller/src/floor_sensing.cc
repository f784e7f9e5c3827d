#include "floor_sensing.h"

#include <cmath>
#include <numbers>

namespace topocover::floor {

bool LooksAhead(const RangeSensorSpec& s) { return std::abs(s.bearing_rad) < 0.2; }

std::optional<double> NearestBeside(const std::vector<RangeSensorSpec>& sensors,
                                    const std::vector<RangeReading>& readings, int side) {
  return NearestSeen(sensors, readings, [side](const RangeSensorSpec& s) {
    return std::abs(s.bearing_rad - side * std::numbers::pi / 2) <= 0.2;
  });
}

std::optional<double> RoomAhead(const std::vector<RangeSensorSpec>& sensors,
                                const std::vector<RangeReading>& readings, double body,
                                bool* ahead_seen) {
  const double body_r = 0.5 * body;
  std::optional<double> room;
  for (std::size_t k = 0; k < sensors.size() && k < readings.size(); ++k) {
    const RangeSensorSpec& spec = sensors[k];
    if (std::abs(spec.bearing_rad) >= 0.4 * std::numbers::pi || !readings[k].distance)
      continue;
    if (ahead_seen && LooksAhead(spec)) *ahead_seen = true;
    const double r = *readings[k].distance;
    constexpr int kRays = 9;
    for (int q = 0; q < kRays; ++q) {
      const double a =
          spec.bearing_rad + spec.half_width_rad * (2.0 * q / (kRays - 1) - 1.0);
      const double lateral = r * std::sin(a);
      if (std::abs(lateral) >= body_r) continue;
      const double s = r * std::cos(a) - std::sqrt(body_r * body_r - lateral * lateral);
      room = room ? std::min(*room, s) : s;
    }
  }
  return room;
}

}  // namespace topocover::floor
