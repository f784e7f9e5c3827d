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
  if (max_steps < 0 || max_steps > kMaxSimulationSteps) {
    if (error) *error = "the step budget must be 0 to 1e12 steps";
    return false;
  }
  return true;
}

namespace {

// What the simulation records at each step: the cells passed, the trace.
class SimObserver final : public RunObserver {
 public:
  SimObserver(const CoveragePlanner& planner, const SimRobot& robot, bool record_trace,
              const GridWorld& world, long long reachable_cells, SimulationResult* result)
      : planner_(planner),
        robot_(robot),
        record_trace_(record_trace),
        result_(result),
        names_(&result->names),
        last_(robot.cell()),
        width_(world.width()),
        timeline_(static_cast<std::size_t>(world.width()) * world.height(),
                  reachable_cells, 0.0, std::vector<std::size_t>{Index(robot.cell())}) {
    result_->path.push_back(last_);
    Record();
  }
  // The budget counts motion commands.
  long long StepsTaken(long long) const override { return robot_.counters().commands; }
  void AfterStep(PlannerStatus) override {
    const CellIndex now = robot_.cell();
    if (now != last_) {
      // Forward commands are straight: fill in the cells passed over.
      const int n = std::abs(now.i - last_.i) + std::abs(now.j - last_.j);
      const int si = (now.i > last_.i) - (now.i < last_.i);
      const int sj = (now.j > last_.j) - (now.j < last_.j);
      for (int k = 1; k <= n; ++k) {
        const CellIndex c{last_.i + k * si, last_.j + k * sj};
        result_->path.push_back(c);
        const std::size_t at = Index(c);
        timeline_.AddMove(static_cast<double>(robot_.counters().commands), 1.0,
                          std::span<const std::size_t>(&at, 1));
      }
      last_ = now;
    }
    Record();
  }

  RunCoverage Coverage() const { return timeline_.Summary(); }

 private:
  std::size_t Index(CellIndex c) const {
    return static_cast<std::size_t>(c.j) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.i);
  }
  void Record() {
    if (!record_trace_) return;
    result_->trace.push_back({robot_.counters().commands, robot_.cell(), robot_.heading(),
                              names_.Intern(planner_.State()),
                              names_.Intern(planner_.Behaviour())});
  }
  const CoveragePlanner& planner_;
  const SimRobot& robot_;
  bool record_trace_;
  SimulationResult* result_;
  NameTable names_;
  CellIndex last_;
  int width_;
  CoverageTimeline timeline_;
};

}  // namespace

SimulationResult RunSimulation(const GridWorld& world, CoveragePlanner& planner,
                               SimRobot& robot, const SimulationOptions& options) {
  SimulationResult result;
  const Grid<std::uint8_t> reachable = world.ReachableFrom(world.start().cell);
  const long long reachable_cells =
      std::count(reachable.data().begin(), reachable.data().end(), std::uint8_t{1});
  result.max_steps =
      options.max_steps > 0 ? options.max_steps : 20 * reachable_cells + 1000;
  RunLoopOptions loop;
  loop.max_steps = result.max_steps;
  // A planner may think without moving, but not forever.
  loop.max_calls = 4 * result.max_steps + 1000;
  SimObserver observer(planner, robot, options.record_trace, world, reachable_cells,
                       &result);
  const RunLoopResult end = RunPlanner(planner, robot, loop, observer);
  switch (end.end) {
    case RunEnd::kFinished:
      result.finished = true;
      break;
    case RunEnd::kBudget:
      if (planner.EndsByItself()) {
        result.failed = true;
        result.failure = "step budget of " + std::to_string(result.max_steps) +
                         " reached before the planner finished";
      }
      break;
    case RunEnd::kCallLimit:
      result.failed = true;
      result.failure =
          "planner made no motion in " + std::to_string(loop.max_calls) + " calls";
      break;
    case RunEnd::kFailed:
    case RunEnd::kStopped:
      result.failed = true;
      result.failure = end.reason;
      break;
  }
  result.stats = ComputeCoverageStats(world, robot.visits(), robot.counters());
  result.coverage = observer.Coverage();
  return result;
}

}  // namespace topocover
