// Runs a coverage planner on the simulated robot and records what happened.
#pragma once

#include "topocover/controller/planner.h"
#include "topocover/controller/run_loop.h"
#include "topocover/core/coverage_timeline.h"
#include "topocover/gridworld/coverage_stats.h"
#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/sim_robot.h"

#include <cstdint>
#include <string>
#include <vector>

namespace topocover {

// The largest step budget (the planner-call budget, 4 steps a call and 1000 more,
// stays far from overflow).
inline constexpr long long kMaxSimulationSteps = 1'000'000'000'000;

struct SimulationOptions {
  // Budget of motion commands (steps), at most kMaxSimulationSteps. 0 picks 20 x
  // reachable cells + 1000, far above what any complete planner needs, so reaching it
  // means a planner bug (or, for random bounce, the end of its run).
  long long max_steps = 0;
  // Record one TraceStep per planner step (pose, state, behaviour).
  bool record_trace = true;

  bool IsValid(std::string* error) const;
};

struct TraceStep {
  long long step = 0;  // motion commands issued so far
  CellIndex cell;
  Heading heading = Heading::kNorth;
  std::uint16_t state = 0;      // index into SimulationResult::names
  std::uint16_t behaviour = 0;  // index into SimulationResult::names
};

struct SimulationResult {
  CoverageStats stats;
  // Every cell the robot stood on, in order, the start first.
  std::vector<CellIndex> path;
  // Coverage over the run (t in motion commands) of the reachable cells.
  RunCoverage coverage;
  std::vector<TraceStep> trace;
  // State and behaviour names referenced by the trace.
  std::vector<std::string> names;
  long long max_steps = 0;
  // The planner ended by itself with coverage complete by its own judgement.
  bool finished = false;
  // The planner failed, or a safety limit stopped it; `failure` says why.
  bool failed = false;
  std::string failure;
};

// `robot` must be on `world` and fresh (at the start). The result's stats are
// computed from the robot's ground truth.
SimulationResult RunSimulation(const GridWorld& world, CoveragePlanner& planner,
                               SimRobot& robot, const SimulationOptions& options = {});

}  // namespace topocover
