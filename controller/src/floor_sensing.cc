#include "floor_sensing.h"

#include <cmath>
#include <numbers>

namespace topocover::floor {

bool LooksAhead(const RangeSensorSpec& s) { return std::abs(s.bearing_rad) < 0.2; }

bool LooksDiagonally(const RangeSensorSpec& s) {
  return std::abs(std::abs(s.bearing_rad) - std::numbers::pi / 4) <= 0.2;
}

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

std::optional<double> ApproachRoom(const std::vector<RangeSensorSpec>& sensors,
                                   const std::vector<RangeReading>& readings, double body,
                                   double gap) {
  const double body_r = 0.5 * body;
  std::optional<double> room;
  auto least = [&room](double s) { room = room ? std::min(*room, s) : s; };
  if (const std::optional<double> points = RoomAhead(sensors, readings, body, nullptr))
    least(*points - gap);
  std::optional<double> nearest, normal_from, reach;
  bool ahead_seen = false;
  for (std::size_t k = 0; k < sensors.size() && k < readings.size(); ++k) {
    const RangeSensorSpec& spec = sensors[k];
    if (std::abs(spec.bearing_rad) >= 0.4 * std::numbers::pi) continue;
    if (LooksAhead(spec)) {
      const double r = spec.max_range * std::cos(spec.half_width_rad);
      reach = reach ? std::min(*reach, r) : r;
      if (readings[k].distance) ahead_seen = true;
    }
    if (!readings[k].distance || (nearest && *readings[k].distance >= *nearest)) continue;
    nearest = *readings[k].distance;
    normal_from = std::max(0.0, std::abs(spec.bearing_rad) - spec.half_width_rad);
  }
  if (nearest) least((*nearest - body_r - gap) / std::cos(*normal_from));
  if (!ahead_seen && reach) least(*reach - body_r - gap);
  return room;
}

bool FlankSeen(const std::vector<RangeSensorSpec>& sensors,
               const std::vector<RangeReading>& readings) {
  std::optional<double> nearest;
  int side = 0;
  for (std::size_t k = 0; k < sensors.size() && k < readings.size(); ++k) {
    if (!LooksAhead(sensors[k]) || !readings[k].distance) continue;
    if (!nearest || *readings[k].distance < *nearest) {
      nearest = readings[k].distance;
      side = sensors[k].offset_left > 0.0 ? 1 : -1;
    }
  }
  if (!nearest) return false;
  for (std::size_t k = 0; k < sensors.size() && k < readings.size(); ++k) {
    if (LooksDiagonally(sensors[k]) && (sensors[k].bearing_rad > 0 ? 1 : -1) == side &&
        readings[k].distance)
      return true;
  }
  return false;
}

}  // namespace topocover::floor
