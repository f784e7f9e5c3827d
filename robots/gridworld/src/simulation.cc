#include "topocover/gridworld/simulation.h"

#include <algorithm>

namespace topocover {
namespace {

class NameTable {
 public:
  explicit NameTable(std::vector<std::string>* names) : names_(names) {}
  std::uint16_t Intern(std::string_view name) {
    for (std::size_t k = 0; k < names_->size(); ++k) {
      if ((*names_)[k] == name) return static_cast<std::uint16_t>(k);
    }
    names_->emplace_back(name);
    return static_cast<std::uint16_t>(names_->size() - 1);
  }

 private:
  std::vector<std::string>* names_;
};

}  // namespace

bool SimulationOptions::IsValid(std::string* error) const {
  if (max_steps < 0) {
    if (error) *error = "--max-steps must not be negative";
    return false;
  }
  return true;
}

SimulationResult RunSimulation(const GridWorld& world, CoveragePlanner& planner,
                               SimRobot& robot, const SimulationOptions& options) {
  SimulationResult result;
  const Grid<std::uint8_t> reachable = world.ReachableFrom(world.start().cell);
  const long long reachable_cells =
      std::count(reachable.data().begin(), reachable.data().end(), std::uint8_t{1});
  result.max_steps =
      options.max_steps > 0 ? options.max_steps : 20 * reachable_cells + 1000;
  // A planner may think without moving, but not forever.
  const long long max_calls = 4 * result.max_steps + 1000;
  NameTable names(&result.names);
  result.path.push_back(robot.cell());
  auto record = [&]() {
    if (!options.record_trace) return;
    result.trace.push_back({robot.counters().commands, robot.cell(), robot.heading(),
                            names.Intern(planner.State()),
                            names.Intern(planner.Behaviour())});
  };
  record();
  long long calls = 0;
  while (true) {
    if (robot.counters().commands >= result.max_steps) {
      if (planner.EndsByItself()) {
        result.failed = true;
        result.failure = "step budget of " + std::to_string(result.max_steps) +
                         " reached before the planner finished";
      }
      break;
    }
    if (++calls > max_calls) {
      result.failed = true;
      result.failure =
          "planner made no motion in " + std::to_string(max_calls) + " calls";
      break;
    }
    const CellIndex before = robot.cell();
    const PlannerStatus status = planner.Step(robot);
    const CellIndex after = robot.cell();
    if (after != before) {
      // Forward commands are straight: fill in the cells passed over.
      const int n = std::abs(after.i - before.i) + std::abs(after.j - before.j);
      const int si = (after.i > before.i) - (after.i < before.i);
      const int sj = (after.j > before.j) - (after.j < before.j);
      for (int k = 1; k <= n; ++k)
        result.path.push_back({before.i + k * si, before.j + k * sj});
    }
    record();
    if (status == PlannerStatus::kFinished) {
      result.finished = true;
      break;
    }
    if (status == PlannerStatus::kFailed) {
      result.failed = true;
      result.failure = planner.FailureReason();
      break;
    }
  }
  result.stats = ComputeCoverageStats(world, robot.visits(), robot.counters());
  return result;
}

}  // namespace topocover
