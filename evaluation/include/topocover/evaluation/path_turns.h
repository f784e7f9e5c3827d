// The turns of a path on the floor and its total rotation (docs/metrics.md, "Over the
// course of a run"). A tracked or odometry path wobbles by a fraction of a millimetre
// from frame to frame, so the path is first simplified (Douglas-Peucker, Boost.
// Geometry) to within `tolerance_mm`; each vertex of what is left turns the heading
// by an angle in [0, pi], and the rotation is their sum. A turn is a group of
// vertices closer together than `merge_mm` (a corner driven round in a few short
// segments, or a turn on the spot seen from above) whose heading changes add up to
// at least `min_turn_deg`: a 90 degree corner is one turn, a strip's U-turn two, a
// smooth arc none, however much it rotates. Positions missing from the path (lost)
// break it: no turn is counted across a gap.
#pragma once

#include "topocover/core/geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct PathTurnsOptions {
  double tolerance_mm = 2.0;  // the simplification's largest offset from the path
  double merge_mm = 30.0;     // vertices closer than this make one turn
  double min_turn_deg = 30.0;

  bool IsValid(std::string* error) const;
};

struct PathTurns {
  long long turns = 0;
  double rotation_rad = 0.0;
};

PathTurns CountTurns(const std::vector<std::optional<Point2d>>& path_mm,
                     const PathTurnsOptions& options = {});

}  // namespace topocover
