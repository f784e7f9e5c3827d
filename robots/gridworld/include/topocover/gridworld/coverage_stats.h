// The thesis's "Show Stats" dialogue (section 6.2, figure 6.8), with the metrics
// of docs/metrics.md: how often each reachable cell was covered, C, ||Pa||, ||Pm||,
// L0 and L.
#pragma once

#include "topocover/core/coverage_metrics.h"
#include "topocover/core/grid.h"
#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/sim_robot.h"

#include <cstdint>

namespace topocover {

struct CoverageStats {
  long long cells_reachable = 0;  // standable and 4-connected to the start
  long long covered = 0;          // reachable cells visited at least once
  long long never = 0, once = 0, twice = 0, more = 0;  // "more": three or more
  long long steps = 0, turns = 0, bumps = 0;
  PathMetrics metrics;  // C, ||Pa|| (forward moves), ||Pm|| = reachable - 1
};

// `visits` counts visits per cell (the start cell counts once).
CoverageStats ComputeCoverageStats(const GridWorld& world,
                                   const Grid<std::uint32_t>& visits,
                                   const MotionCounters& counters);

}  // namespace topocover
