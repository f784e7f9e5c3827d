// A known-map reference path on a continuous floor: the boustrophedon a planner that
// knew the arena exactly would drive with the same body, against which a trial's C
// and L can be read (the floor's counterpart of the grid's BoustrophedonOracle).
//
// The robot's centre keeps to `space`: the floor the centre may reach from the start
// (ArenaFloor::centres) shrunk by `gap_mm`. Strips are the chords of `space` along
// lines `strip_step_mm` apart in the strip direction, the first and the last touching
// the space's extremes across them. They are driven in a greedy order: from where the
// robot stands, next the strip whose nearer end is nearest along the floor (a
// Dijkstra search on a raster of the space). A strip's end is joined to the next
// strip's along the space's boundary when both lie on the same ring and that walk is
// at most `contour_ratio` times the shortest way (the wedge between two strip ends
// at a wall at an angle is swept, vertices as far as the body fits); otherwise by the
// straight line when it stays in the space, else by the raster's shortest path with
// its corners cut wherever a straight line stays in the space.
//
// It is a reference, not a bound: its C is what such a zigzag reaches (the cusps
// between strip ends it does not join stay), its L what that zigzag costs with this
// greedy order.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"
#include "topocover/evaluation/arena_floor.h"

#include <string>
#include <vector>

namespace topocover {

struct FloorOracleOptions {
  double strip_step_mm = 0.0;     // between strips; 0: the body's diameter
  double gap_mm = 3.0;            // kept between the body and every surface
  double strip_angle_deg = 90.0;  // the strips' direction, counter-clockwise from +x
  // A join follows the boundary when that is at most this many times the shortest way.
  double contour_ratio = 2.0;
  double travel_mm_per_px = 2.0;  // the travel planner's raster
  // Before the strips, once round every ring of the space (the outline's and each
  // obstacle's, nearest first): the floor along every surface swept, at a longer path.
  bool perimeter_first = false;

  bool IsValid(std::string* error) const;
};

struct FloorOraclePlan {
  std::vector<Point2d> path_mm;      // from the start, floor mm
  int strips = 0;                    // strip chords driven
  int contour_joins = 0;             // joins along the space's boundary
  int straight_joins = 0;            // joins by a straight line
  int planned_travels = 0;           // joins by the raster's shortest path
  int unreached_strips = 0;          // chords the travel raster has no way to
  int unreached_rings = 0;           // with perimeter_first: rings it has no way to
  double strip_mm = 0, join_mm = 0;  // the path's length on strips and between them
  double perimeter_mm = 0;           // on the rings, with perimeter_first
};

// Errors: invalid options, a body (with its gap) that does not fit at the start.
// `floor` is read as built (BuildArenaFloor); the start is the robot's first position.
Result<FloorOraclePlan> PlanFloorOracle(const ArenaFloor& floor, const Point2d& start_mm,
                                        const FloorOracleOptions& options = {});

}  // namespace topocover
