// The arena's floor as exact regions (floor mm): where the floor is free, where the
// robot's centre may be, and the floor its body can sweep from its start: the
// coverable area that C divides by and ||Pm|| is cut from (docs/metrics.md).
#pragma once

#include "topocover/core/error.h"
#include "topocover/environment/arena.h"
#include "topocover/evaluation/floor_region.h"

#include <string>

namespace topocover {

struct FloorGeometryOptions {
  // The largest gap, mm, between a circle (a disc, a buffer's rounded end) and the
  // chords that stand for it.
  double arc_tolerance_mm = 0.001;
  bool IsValid(std::string* error) const;
};

struct ArenaFloor {
  Arena arena;
  double robot_diameter_mm = 55.0;
  FloorGeometryOptions options;
  // Inside the outline and off every wall's body and disc (a zero-thickness wall
  // takes no floor).
  FloorRegion free;
  // Where the body's centre may be: inside the outline shrunk by the radius and at
  // least a radius from every wall and disc.
  FloorRegion centres;
  // The floor the body sweeps from those centres (the centres grown back by the
  // radius): all of them, or after RestrictToReachable those it reaches from its
  // start.
  FloorRegion coverable;
};

// Errors name the arena's source when the robot's diameter is not a positive number.
Result<ArenaFloor> BuildArenaFloor(const Arena& arena, double robot_diameter_mm,
                                   const FloorGeometryOptions& options = {});

// Keeps of the coverable floor only what the body reaches from `start_mm` (floor mm;
// the robot's first position): the part of `centres` that holds the start, or, when
// no part does (a position a little off where the body fits), the nearest within a
// radius. Returns false, changing nothing, when none is that near.
bool RestrictToReachable(ArenaFloor* floor, const Point2d& start_mm);

}  // namespace topocover
