// A coverage planner drives a Robot a step at a time, so that the runner (simulator,
// Khepera trial: run_loop.h) can record a trace and enforce a budget between steps.
#pragma once

#include "topocover/controller/robot.h"

#include <string>
#include <string_view>

namespace topocover {

enum class PlannerStatus {
  // Issued a command (or decided on one); call Step again.
  kRunning,
  // Coverage is complete by the planner's own judgement.
  kFinished,
  // The planner cannot go on; FailureReason() says why.
  kFailed,
};

class CoveragePlanner {
 public:
  virtual ~CoveragePlanner() = default;

  virtual std::string_view Name() const = 0;

  // One step: usually one motion command to `robot`; a planner may issue several in
  // one step where a move is several commands (a sideways step: a turn, a move and a
  // turn), or none while it decides. Runners budget what they count (run_loop.h).
  virtual PlannerStatus Step(Robot& robot) = 0;

  // The current state and behaviour, for traces and views ("" when not applicable).
  virtual std::string_view State() const { return ""; }
  virtual std::string_view Behaviour() const { return ""; }

  virtual std::string FailureReason() const { return ""; }

  // False for planners that never finish on their own (random bounce): for them a
  // runner's step budget is the normal end of a run, not a failure.
  virtual bool EndsByItself() const { return true; }
};

}  // namespace topocover
