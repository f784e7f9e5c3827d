// A rasterised world: which cells are obstacles, and where the robot starts.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/grid.h"
#include "topocover/core/heading.h"
#include "topocover/environment/environment.h"

#include <cstdint>
#include <optional>
#include <string>

namespace topocover {

struct StartCell {
  CellIndex cell;
  Heading heading = Heading::kNorth;
};

struct WorldMap {
  // 1 where the cell is an obstacle, 0 where it is free.
  Grid<std::uint8_t> obstacle;
  // Where the map came from (for errors), and the requested start, if any.
  std::optional<StartCell> start;
  std::string source;
  int start_line = 0;
};

struct RasterOptions {
  // Size of one grid cell in millimetres, used only for `units mm` environments.
  // Default: the Khepera's body diameter, so one cell is one robot.
  double cell_size_mm = 55.0;

  bool IsValid(std::string* error) const;
};

// Rasterises the shapes onto a grid (docs/environment-format.md): a line marks every
// cell it passes through, a circle every cell whose centre lies within r. The
// border cells are not marked here; GridWorld always treats them as obstacles.
Result<WorldMap> Rasterize(const Environment& env, const RasterOptions& options = {});

// Low-level rasterisers, in cell coordinates; shapes are clipped to the grid.
void RasterizeLine(const LineShape& line, Grid<std::uint8_t>* grid);
void RasterizeCircle(const CircleShape& circle, Grid<std::uint8_t>* grid);

}  // namespace topocover
