#include "topocover/controller/run_loop.h"

namespace topocover {

bool RunLoopOptions::IsValid(std::string* error) const {
  if (max_steps < 0 || max_calls < 0) {
    if (error) *error = "the step budget and the call limit must not be negative";
    return false;
  }
  return true;
}

RunLoopResult RunPlanner(CoveragePlanner& planner, Robot& robot,
                         const RunLoopOptions& options, RunObserver& observer) {
  RunLoopResult r;
  while (true) {
    if (std::string why = observer.StopReason(); !why.empty()) {
      r.end = RunEnd::kStopped;
      r.reason = std::move(why);
      return r;
    }
    if (options.max_steps > 0 && observer.StepsTaken(r.calls) >= options.max_steps) {
      r.end = RunEnd::kBudget;
      return r;
    }
    if (options.max_calls > 0 && r.calls >= options.max_calls) {
      r.end = RunEnd::kCallLimit;
      return r;
    }
    const PlannerStatus status = planner.Step(robot);
    ++r.calls;
    observer.AfterStep(status);
    if (std::string why = observer.StopReason(); !why.empty()) {
      r.end = RunEnd::kStopped;
      r.reason = std::move(why);
      return r;
    }
    if (status == PlannerStatus::kFinished) {
      r.end = RunEnd::kFinished;
      return r;
    }
    if (status == PlannerStatus::kFailed) {
      r.end = RunEnd::kFailed;
      r.reason = planner.FailureReason();
      return r;
    }
  }
}

}  // namespace topocover
