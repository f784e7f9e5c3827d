#include "topocover/gridworld/coverage_stats.h"

namespace topocover {

CoverageStats ComputeCoverageStats(const GridWorld& world,
                                   const Grid<std::uint32_t>& visits,
                                   const MotionCounters& counters) {
  CoverageStats s;
  const Grid<std::uint8_t> reachable = world.ReachableFrom(world.start().cell);
  for (std::size_t k = 0; k < reachable.size(); ++k) {
    if (!reachable.data()[k]) continue;
    ++s.cells_reachable;
    switch (const std::uint32_t v = visits.data()[k]; v) {
      case 0:
        ++s.never;
        break;
      case 1:
        ++s.once;
        break;
      case 2:
        ++s.twice;
        break;
      default:
        ++s.more;
        break;
    }
  }
  s.covered = s.cells_reachable - s.never;
  s.steps = counters.commands;
  s.turns = counters.turns;
  s.bumps = counters.bumps;
  s.metrics = ComputePathMetrics(static_cast<double>(s.covered),
                                 static_cast<double>(s.cells_reachable),
                                 static_cast<double>(counters.forward_moves),
                                 GridMinimalPathLength(s.cells_reachable));
  return s;
}

}  // namespace topocover
