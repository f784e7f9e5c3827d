// Landmark detection for the slice decomposition (source thesis, section 3): after
// the robot has covered a strip, the runs of safe, not yet covered cells beside it
// tell whether the topology of the free segments crossing the sweep changes there.
//
// - a split: the strip is beside two or more runs on the sweep side (an obstacle
//   begins in the middle of the strip's extent);
// - a merge: the run the robot continues into reaches, along the strip, past the
//   strip's own extent to cells of the strip's column the robot may stand on (two
//   segments of this column join in the next one);
// - back-side runs: cells beside the strip on the side already swept that are not
//   covered, which a merge from an uncovered region leaves behind.
#pragma once

#include "topocover/controller/free_space_belief.h"

#include <optional>
#include <vector>

namespace topocover {

// A run of cells of one column (fixed v), from u = lo to u = hi inclusive.
struct CellRun {
  int column = 0;
  int lo = 0, hi = 0;
  friend bool operator==(const CellRun&, const CellRun&) = default;
};

struct StripTopology {
  std::vector<CellRun> sweep_side;  // safe, unvisited runs beside the strip, sweep side
  std::vector<CellRun> back_side;   // the same on the other side
  // Index into sweep_side of the run the zigzag continues into (the nearest to the
  // robot's end of the strip), if any.
  std::optional<std::size_t> continuation;
  bool split = false;
  bool merge = false;
};

// `strip` is the covered strip; `sweep` is +1 (towards +v) or -1; `robot_u` is where
// along the strip the robot stands. Runs are extended along their column, past the
// strip's extent, as far as the belief shows safe unvisited cells.
StripTopology AnalyseStrip(const FreeSpaceBelief& belief, const CellRun& strip, int sweep,
                           int robot_u);

// The maximal safe, unvisited run of column `column` containing u (nullopt if that
// cell is not safe and unvisited).
std::optional<CellRun> RunThrough(const FreeSpaceBelief& belief, int column, int u);

}  // namespace topocover
