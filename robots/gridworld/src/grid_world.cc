#include "topocover/gridworld/grid_world.h"

#include <deque>

namespace topocover {

Result<GridWorld> GridWorld::Create(WorldMap map) {
  GridWorld world;
  world.obstacle_ = std::move(map.obstacle);
  const int w = world.obstacle_.width(), h = world.obstacle_.height();
  for (int i = 0; i < w; ++i) {
    world.obstacle_(i, 0) = 1;
    world.obstacle_(i, h - 1) = 1;
  }
  for (int j = 0; j < h; ++j) {
    world.obstacle_(0, j) = 1;
    world.obstacle_(w - 1, j) = 1;
  }
  world.standable_ = StandableCells(world.obstacle_);
  if (map.start) {
    if (!world.IsStandable(map.start->cell)) {
      const CellIndex c = map.start->cell;
      return Error{"start cell (" + std::to_string(c.i) + ", " + std::to_string(c.j) +
                       ") is not a cell the robot may stand on (it must be free with no "
                       "obstacle among its 8 neighbours)",
                   map.source, map.start_line};
    }
    world.start_ = *map.start;
    return world;
  }
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (world.standable_(i, j)) {
        world.start_ = StartCell{{i, j}, Heading::kNorth};
        return world;
      }
    }
  }
  return Error{
      "the world has no cell the robot may stand on (every free cell is within "
      "one cell of an obstacle)",
      map.source};
}

Grid<std::uint8_t> GridWorld::ReachableFrom(CellIndex start) const {
  Grid<std::uint8_t> reached(width(), height(), 0);
  if (!IsStandable(start)) return reached;
  std::deque<CellIndex> queue{start};
  reached[start] = 1;
  static constexpr CellIndex kSteps[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!queue.empty()) {
    const CellIndex c = queue.front();
    queue.pop_front();
    for (const CellIndex d : kSteps) {
      const CellIndex n{c.i + d.i, c.j + d.j};
      if (IsStandable(n) && !reached[n]) {
        reached[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return reached;
}

WorldCensus CountCells(const GridWorld& world) {
  WorldCensus n;
  for (int j = 0; j < world.height(); ++j) {
    for (int i = 0; i < world.width(); ++i) {
      n.obstacle += world.IsObstacle({i, j});
      n.standable += world.IsStandable({i, j});
    }
  }
  const Grid<std::uint8_t> reachable = world.ReachableFrom(world.start().cell);
  for (std::uint8_t v : reachable.data()) n.reachable += v != 0;
  return n;
}

}  // namespace topocover
