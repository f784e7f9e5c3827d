// The world view (source thesis, section 6.2): obstacles black, free cells the
// robot may stand on white until covered, then shaded darker the more often
// covered; free cells too close to an obstacle to stand on in light grey; the
// robot's path drawn over it in red.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/grid.h"
#include "topocover/gridworld/grid_world.h"

#include <cstdint>
#include <string>
#include <vector>

namespace topocover {

struct WorldImageOptions {
  // Pixels per cell; 0 picks the largest of 1..16 that keeps the image within
  // 800 pixels on its longer side.
  int pixels_per_cell = 0;
  // Draw the path (only when pixels_per_cell >= 3, where it stays readable).
  bool draw_path = true;
};

// Writes a PNG; an unwritable path is an Error naming it.
Status WriteWorldImage(const std::string& path, const GridWorld& world,
                       const Grid<std::uint32_t>& visits,
                       const std::vector<CellIndex>& path_cells,
                       const WorldImageOptions& options = {});

}  // namespace topocover
