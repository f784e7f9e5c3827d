// One simulator run as a library call: the world loaded, the planner made, the run,
// its documents and its folder (`topocover sim` maps flags onto SimJobOptions).
#pragma once

#include "topocover/controller/planner_factory.h"
#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/sim_robot.h"
#include "topocover/gridworld/simulation.h"
#include "topocover/gridworld/world_source.h"

#include "run_json.h"

#include <memory>
#include <string>

namespace topocover::cli {

struct SimJobOptions {
  WorldSource world;
  std::string planner =
      "topological";             // topological, boustrophedon-oracle, random-bounce
  std::uint64_t seed = 1;        // random-bounce's
  SimRobotOptions robot;         // the sensors' range, ...
  SimulationOptions simulation;  // the step budget, the trace

  bool IsValid(std::string* error) const;  // the error names the flag's option
};

struct SimJob {
  RunInfo info;
  GridWorld world;
  std::unique_ptr<CoveragePlanner> planner;
  SimulationResult result;
  Grid<std::uint32_t> visits;  // per cell, the robot's visits
  double seconds = 0;          // the run's wall time

  // The topological controller, when that is the planner.
  const TopologicalCoverage* controller() const;
  // The figures as `topocover sim` prints them.
  std::string BriefReport() const;
};

// Errors are the world's (file, line) or the planner's.
Result<SimJob> RunSimJob(const SimJobOptions& options);

// The planner of that name (kPlannerNames) for a run on `world` (the oracle reads its
// obstacles; random bounce takes `seed`).
Result<std::unique_ptr<CoveragePlanner>> MakePlannerOn(const GridWorld& world,
                                                       std::string_view name,
                                                       std::uint64_t seed = 1);

// The topological controller on an environment's text (the editor's Run): its run
// record, or the parser's or the world's error.
Result<RunRecord> SimulateEnvironmentText(const std::string& text,
                                          const std::string& name);

// DIR/run.json, report.html, world.png and, for the topological controller, map.png;
// `record`, when given, gets the run's record as written.
Status WriteSimFolder(const std::string& dir, const SimJob& job,
                      RunRecord* record = nullptr);

}  // namespace topocover::cli
