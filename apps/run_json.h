// JSON documents of a simulation run: the summary `topocover sim --json` prints,
// and run.json, which adds the path and the trace (docs/run-json.md).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/simulation.h"

namespace topocover::cli {

struct RunInfo {
  std::string env;       // the environment's source ("embedded:default" or a path)
  std::string planner;
  std::uint64_t seed = 0;
  double sensor_range = 0;
};

nlohmann::json SummaryJson(const RunInfo& info, const GridWorld& world,
                           const SimulationResult& result);
// The summary plus "path" ([[i, j], ...]) and "trace".
nlohmann::json RunJson(const RunInfo& info, const GridWorld& world,
                       const SimulationResult& result);

}  // namespace topocover::cli
