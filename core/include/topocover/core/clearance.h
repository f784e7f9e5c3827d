// The clearance rule of the grid robot: a cell may be stood on when it is free and
// no cell within `clearance` (Chebyshev distance) is an obstacle. Cells outside the
// grid count as obstacles.
#pragma once

#include "topocover/core/grid.h"

#include <cstdint>

namespace topocover {

// 1 where a cell may be stood on, 0 elsewhere.
Grid<std::uint8_t> StandableCells(const Grid<std::uint8_t>& obstacle, int clearance = 1);

}  // namespace topocover
