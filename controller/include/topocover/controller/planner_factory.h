// The coverage planners by name, for the commands that let a user choose one.
#pragma once

#include "topocover/controller/planner.h"
#include "topocover/core/error.h"
#include "topocover/core/grid.h"
#include "topocover/core/heading.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

namespace topocover {

// topological: the thesis's controller (grid motion); boustrophedon-oracle: the
// zigzag over the known grid, the reference for L; random-bounce: the baseline.
inline constexpr std::array<std::string_view, 3> kPlannerNames = {
    "topological", "boustrophedon-oracle", "random-bounce"};

struct PlannerChoice {
  std::string_view name = "topological";
  std::uint64_t seed = 1;  // random-bounce's
  // The oracle's: the known obstacles (non-zero cells) and the start.
  const Grid<std::uint8_t>* known_obstacles = nullptr;
  CellIndex start;
  Heading start_heading = Heading::kNorth;
};

// Errors name the planner when it is unknown, or the oracle without a known grid.
Result<std::unique_ptr<CoveragePlanner>> MakePlanner(const PlannerChoice& choice);

}  // namespace topocover
