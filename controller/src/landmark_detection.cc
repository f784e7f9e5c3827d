#include "topocover/controller/landmark_detection.h"

#include <algorithm>
#include <cstdlib>

namespace topocover {
namespace {

std::vector<CellRun> RunsBeside(const FreeSpaceBelief& belief, const CellRun& strip,
                                int column) {
  std::vector<CellRun> runs;
  for (int u = strip.lo; u <= strip.hi; ++u) {
    if (!runs.empty() && u <= runs.back().hi) continue;  // inside the last run
    if (std::optional<CellRun> run = RunThrough(belief, column, u)) runs.push_back(*run);
  }
  return runs;
}

int DistanceTo(const CellRun& run, int u) {
  if (u < run.lo) return run.lo - u;
  if (u > run.hi) return u - run.hi;
  return 0;
}

}  // namespace

std::optional<CellRun> RunThrough(const FreeSpaceBelief& belief, int column, int u) {
  if (!belief.IsSafeUnvisited({u, column})) return std::nullopt;
  CellRun run{column, u, u};
  while (belief.IsSafeUnvisited({run.lo - 1, column})) --run.lo;
  while (belief.IsSafeUnvisited({run.hi + 1, column})) ++run.hi;
  return run;
}

StripTopology AnalyseStrip(const FreeSpaceBelief& belief, const CellRun& strip, int sweep,
                           int robot_u) {
  StripTopology t;
  t.sweep_side = RunsBeside(belief, strip, strip.column + sweep);
  t.back_side = RunsBeside(belief, strip, strip.column - sweep);
  if (t.sweep_side.empty()) return t;
  std::size_t best = 0;
  for (std::size_t k = 1; k < t.sweep_side.size(); ++k) {
    if (DistanceTo(t.sweep_side[k], robot_u) < DistanceTo(t.sweep_side[best], robot_u))
      best = k;
  }
  t.continuation = best;
  t.split = t.sweep_side.size() >= 2;
  const CellRun& next = t.sweep_side[best];
  // Past the strip's ends, does the next run lie beside cells of this column the
  // robot may stand on (another segment of this column)?
  for (int u = next.lo; u < strip.lo && !t.merge; ++u)
    t.merge = belief.IsSafe({u, strip.column});
  for (int u = strip.hi + 1; u <= next.hi && !t.merge; ++u) {
    t.merge = belief.IsSafe({u, strip.column});
  }
  return t;
}

}  // namespace topocover
