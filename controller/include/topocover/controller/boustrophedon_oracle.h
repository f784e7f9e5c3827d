// The reference planner for L: an offline boustrophedon cell decomposition of the
// known grid (Choset's BCD on cells: strips are the maximal free runs of one
// column, a cell is a chain of strips in consecutive columns that overlap one to
// one), each cell covered by a zigzag whose strip transitions are shortest paths,
// the cells taken greedily nearest first with shortest transits between them. The
// only planner allowed to read the known grid: it is what a planner that knew the
// world could do, against which the online controller's L is judged.
#pragma once

#include "topocover/controller/planner.h"
#include "topocover/core/grid.h"
#include "topocover/core/heading.h"

#include <cstdint>
#include <vector>

namespace topocover {

class BoustrophedonOracle final : public CoveragePlanner {
 public:
  // `obstacle` is the world's obstacle grid (1 = obstacle) in cells, border
  // included; the robot starts at `start` facing `heading` and keeps one cell of
  // clearance (it stands only where no obstacle is among the 8 neighbours).
  BoustrophedonOracle(const Grid<std::uint8_t>& obstacle, CellIndex start,
                      Heading heading);

  std::string_view Name() const override { return "boustrophedon-oracle"; }
  PlannerStatus Step(Robot& robot) override;
  std::string_view State() const override { return "oracle"; }
  std::string_view Behaviour() const override;
  std::string FailureReason() const override { return failure_; }

  // The planned cells, in order, the start first; and the decomposition's size.
  const std::vector<CellIndex>& plan() const { return plan_; }
  int cells() const { return cells_; }

 private:
  std::vector<CellIndex> plan_;
  std::vector<bool> transit_;  // plan_[k] reached by a transit (not along a strip)
  std::size_t next_ = 1;
  Heading heading_;
  int cells_ = 0;
  std::string failure_;
};

}  // namespace topocover
