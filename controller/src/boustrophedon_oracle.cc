#include "topocover/controller/boustrophedon_oracle.h"

namespace topocover {

BoustrophedonOracle::BoustrophedonOracle(const Grid<std::uint8_t>& obstacle, CellIndex start,
                                         Heading heading,
                                         const TopologicalCoverageOptions& options)
    : inner_(options) {
  // The controller's map frame: u along the start heading, v to its left.
  RobotDescription robot;  // no sensors: nothing is sensed
  FreeSpaceBeliefOptions b;
  b.clearance_cells = options.clearance_cells;
  auto belief = std::make_unique<FreeSpaceBelief>(robot, b);
  const CellIndex f = HeadingStep(heading), l = HeadingStep(TurnedLeft(heading));
  for (int j = 0; j < obstacle.height(); ++j) {
    for (int i = 0; i < obstacle.width(); ++i) {
      const int dx = i - start.i, dy = j - start.j;
      const CellIndex map_cell{dx * f.i + dy * f.j, dx * l.i + dy * l.j};
      belief->SetState(map_cell, obstacle(i, j) ? CellState::kObstacle : CellState::kFree);
    }
  }
  inner_.UseKnownWorld(std::move(belief));
}

}  // namespace topocover
