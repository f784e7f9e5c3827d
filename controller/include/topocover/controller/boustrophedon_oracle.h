// The reference planner for L: the same sweep, decomposition and travel as the
// topological controller, but with the world known in advance (it reads the grid
// instead of sensing), so every decision is made with complete knowledge and every
// transit is a shortest path. The only planner allowed to read the known grid.
#pragma once

#include <cstdint>
#include <memory>

#include "topocover/controller/topological_coverage.h"
#include "topocover/core/grid.h"
#include "topocover/core/heading.h"

namespace topocover {

class BoustrophedonOracle final : public CoveragePlanner {
 public:
  // `obstacle` is the world's obstacle grid (1 = obstacle) in cells; the robot
  // starts at `start` facing `heading`.
  BoustrophedonOracle(const Grid<std::uint8_t>& obstacle, CellIndex start, Heading heading,
                      const TopologicalCoverageOptions& options = {});

  std::string_view Name() const override { return "boustrophedon-oracle"; }
  PlannerStatus Step(Robot& robot) override { return inner_.Step(robot); }
  std::string_view State() const override { return inner_.State(); }
  std::string_view Behaviour() const override { return inner_.Behaviour(); }
  std::string FailureReason() const override { return inner_.FailureReason(); }
  const TopologicalCoverage& inner() const { return inner_; }

 private:
  TopologicalCoverage inner_;
};

}  // namespace topocover
