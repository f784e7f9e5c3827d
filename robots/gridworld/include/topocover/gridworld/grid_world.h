// The simulated world of the source thesis (section 6.2): a uniform grid of
// obstacle and free cells, where the robot may stand only on a free cell with no
// obstacle among its 8 neighbours (one cell of clearance). Border cells are always
// obstacles.
#pragma once

#include "topocover/core/clearance.h"
#include "topocover/core/error.h"
#include "topocover/core/grid.h"
#include "topocover/gridworld/world_map.h"

#include <cstdint>
#include <string>
#include <vector>

namespace topocover {

class GridWorld {
 public:
  // Builds the world from a rasterised map: marks the border, derives the cells the
  // robot may stand on, and resolves the start (the map's, which must be a cell the
  // robot may stand on, or the southernmost then westernmost such cell, facing
  // north). Errors name the start's source line.
  static Result<GridWorld> Create(WorldMap map);

  int width() const { return obstacle_.width(); }
  int height() const { return obstacle_.height(); }
  bool IsObstacle(CellIndex c) const {
    return !obstacle_.Contains(c) || obstacle_[c] != 0;
  }
  // Free and with no obstacle among its 8 neighbours.
  bool IsStandable(CellIndex c) const {
    return standable_.Contains(c) && standable_[c] != 0;
  }
  const Grid<std::uint8_t>& obstacles() const { return obstacle_; }
  const Grid<std::uint8_t>& standable() const { return standable_; }
  const StartCell& start() const { return start_; }

  // Cells the robot may stand on that are 4-connected to the start, as a mask.
  Grid<std::uint8_t> ReachableFrom(CellIndex start) const;

 private:
  Grid<std::uint8_t> obstacle_;
  Grid<std::uint8_t> standable_;
  StartCell start_;
};

// How many cells of a world are obstacles, may be stood on, and are reachable (4-
// connected, standable) from its start.
struct WorldCensus {
  long long obstacle = 0;
  long long standable = 0;
  long long reachable = 0;
};
WorldCensus CountCells(const GridWorld& world);

}  // namespace topocover
