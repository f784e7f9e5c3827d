// The turns of a path, its total rotation and its strips (docs/metrics.md, "Over the
// course of a run"); lengths in the path's unit (mm on the floor, cells on the grid).
// A tracked or odometry path wobbles by a fraction of a millimetre from frame to
// frame, so the path is first simplified (Douglas-Peucker, Boost.Geometry) to within
// `tolerance`; each vertex of what is left turns the heading by an angle in [0, pi],
// and the rotation is their sum. A turn is a group of vertices closer together than
// `merge_length` (a corner driven round in a few short segments, or a turn on the
// spot seen from above) whose heading changes add up to at least `min_turn_deg`: a 90
// degree corner is one turn, a strip's U-turn two, a smooth arc none, however much it
// rotates. A strip is a straight segment of the simplified path at least
// `min_strip_length` long (a boustrophedon's lanes, not the steps between them).
// Positions missing from the path (lost) break it: no turn is counted across a gap.
#pragma once

#include "topocover/core/geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct PathTurnsOptions {
  // The simplification's largest offset from the path (positive: a grid path takes a
  // small fraction of a cell).
  double tolerance = 2.0;
  double merge_length = 30.0;  // vertices closer than this make one turn
  double min_turn_deg = 30.0;
  double min_strip_length = 165.0;  // three Khepera bodies

  bool IsValid(std::string* error) const;
};

struct PathTurns {
  long long turns = 0;
  double rotation_rad = 0.0;
  long long strips = 0;
};

PathTurns CountTurns(const std::vector<std::optional<Point2d>>& path_mm,
                     const PathTurnsOptions& options = {});

}  // namespace topocover
