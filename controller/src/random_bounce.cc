#include "topocover/controller/random_bounce.h"

namespace topocover {

RandomBounce::RandomBounce(const RandomBounceOptions& options)
    : options_(options), rng_(options.seed) {}

std::string_view RandomBounce::Behaviour() const {
  return pending_turns_ == 0 ? "forward" : "turn";
}

PlannerStatus RandomBounce::Step(Robot& robot) {
  if (pending_turns_ > 0) {
    robot.TurnLeft();
    --pending_turns_;
    return PlannerStatus::kRunning;
  }
  if (pending_turns_ < 0) {
    robot.TurnRight();
    ++pending_turns_;
    return PlannerStatus::kRunning;
  }
  const MotionOutcome outcome = robot.Forward(options_.step_length);
  if (outcome.bumped) {
    // Modulo keeps the choice identical across standard libraries, unlike
    // std::uniform_int_distribution.
    switch (rng_() % 3) {
      case 0:
        pending_turns_ = 1;
        break;  // left
      case 1:
        pending_turns_ = -1;
        break;  // right
      default:
        pending_turns_ = 2;
        break;  // around
    }
  }
  return PlannerStatus::kRunning;
}

}  // namespace topocover
