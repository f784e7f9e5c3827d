// The run loop the simulator and the Khepera trial share: a planner drives a robot
// until it finishes, fails, runs out of its budget or is stopped. What a runner
// records along the way, and what its budget counts, is its observer's.
#pragma once

#include "topocover/controller/planner.h"

#include <string>

namespace topocover {

struct RunLoopOptions {
  // The budget, in what RunObserver::StepsTaken counts; 0 = none.
  long long max_steps = 0;
  // Planner steps allowed in all (a planner may think without moving, but not
  // forever); 0 = none.
  long long max_calls = 0;

  bool IsValid(std::string* error) const;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // What the budget counts, after `calls` planner steps (by default, the steps).
  virtual long long StepsTaken(long long calls) const { return calls; }
  // After each planner step, with what it returned.
  virtual void AfterStep(PlannerStatus status) { static_cast<void>(status); }
  // Non-empty: the run stops, for this reason (a signal, a lost link). Asked before
  // each step and after it.
  virtual std::string StopReason() const { return {}; }
};

enum class RunEnd {
  kFinished,   // the planner ended with coverage complete by its own judgement
  kFailed,     // the planner failed; `reason` is its FailureReason()
  kBudget,     // the budget of steps ran out
  kCallLimit,  // max_calls planner steps were taken
  kStopped,    // the observer stopped it; `reason` is its StopReason()
};

struct RunLoopResult {
  RunEnd end = RunEnd::kFinished;
  std::string reason;
  long long calls = 0;  // planner steps taken
};

RunLoopResult RunPlanner(CoveragePlanner& planner, Robot& robot,
                         const RunLoopOptions& options, RunObserver& observer);

}  // namespace topocover
