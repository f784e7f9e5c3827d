// Shortest paths over the cells a FreeSpaceBelief says are safe: what the travel
// state drives along between map nodes. 4-connected moves of one cell; among paths
// with the fewest moves, the one with the fewest turns.
#pragma once

#include "topocover/controller/free_space_belief.h"

#include <optional>
#include <vector>

namespace topocover {

// Cells from `from` (excluded) to `to` (included); nullopt when `to` cannot be
// reached over safe cells. `start_dir` is the robot's direction at `from`.
std::optional<std::vector<CellIndex>> SafePath(const FreeSpaceBelief& belief,
                                               CellIndex from, int start_dir,
                                               CellIndex to);

}  // namespace topocover
