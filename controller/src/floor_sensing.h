// Sensor geometry on a continuous floor: what a robot's range readings say lies
// ahead of it and beside it. Each reading is a point somewhere in its sensor's
// field; where it matters, the worst case over the field is taken.
#pragma once

#include "topocover/controller/robot.h"

#include <algorithm>
#include <optional>
#include <vector>

namespace topocover::floor {

// A sensor that looks along the heading (the Khepera's two forward ones; which side
// of the line each sits on is its offset_left).
bool LooksAhead(const RangeSensorSpec& s);
// A sensor that looks 45 degrees off the heading, to either side.
bool LooksDiagonally(const RangeSensorSpec& s);

// The nearest of `readings` whose sensor `in_field` accepts; nullopt when none saw
// anything.
template <typename InField>
std::optional<double> NearestSeen(const std::vector<RangeSensorSpec>& sensors,
                                  const std::vector<RangeReading>& readings,
                                  InField in_field) {
  std::optional<double> nearest;
  for (std::size_t k = 0; k < sensors.size() && k < readings.size(); ++k) {
    if (!readings[k].distance || !in_field(sensors[k])) continue;
    nearest = nearest ? std::min(*nearest, *readings[k].distance) : *readings[k].distance;
  }
  return nearest;
}

// The nearest reading of the sensors facing `side` (+1 left, -1 right of the
// heading, within 0.2 rad of square to it).
std::optional<double> NearestBeside(const std::vector<RangeSensorSpec>& sensors,
                                    const std::vector<RangeReading>& readings, int side);

// How far a body of diameter `body` can go straight on before it may touch what the
// front half's sensors see (a point beside the swept band does not count); nullopt
// when nothing lies in the way. `ahead_seen`: set when a forward sensor saw something.
std::optional<double> RoomAhead(const std::vector<RangeSensorSpec>& sensors,
                                const std::vector<RangeReading>& readings, double body,
                                bool* ahead_seen);

// How far a body of diameter `body` can go straight on and stay `gap` from what the
// front half's sensors see, or may fail to see: the least of
//  - RoomAhead (each reading a point somewhere in its field);
//  - the nearest reading taken as a straight wall's distance, its normal no nearer
//    the heading than the edge of that sensor's field (a wall at any angle);
//  - when no forward sensor sees anything, their reach: nothing nearer is there.
// nullopt when no front-half sensor reaches ahead.
std::optional<double> ApproachRoom(const std::vector<RangeSensorSpec>& sensors,
                                   const std::vector<RangeReading>& readings, double body,
                                   double gap);

// Whether the 45 degree sensor on the side of the nearer forward reading sees
// something too. A wall at an angle or a corner ahead shows there; a wall seen edge on
// (running away beside the body, its end beside the front, where no field reaches)
// shows to the forward sensors alone. False when no forward sensor sees anything.
bool FlankSeen(const std::vector<RangeSensorSpec>& sensors,
               const std::vector<RangeReading>& readings);

// How far the body may go towards something read `reading` from its centre and stop
// `gap` short of it (negative: it is nearer than that already).
inline double RoomBefore(double body, double reading, double gap) {
  return reading - 0.5 * body - gap;
}

}  // namespace topocover::floor
