#include "topocover/gridworld/sim_robot.h"

#include <cmath>
#include <numbers>

namespace topocover {

bool SimRobotOptions::IsValid(std::string* error) const {
  if (!(sensor_range_cells >= 1.0) || !(sensor_range_cells <= 1000.0)) {
    if (error) *error = "sensor range must be between 1 and 1000 cells";
    return false;
  }
  return true;
}

SimRobot::SimRobot(const GridWorld& world, const SimRobotOptions& options)
    : world_(world),
      stencil_(options.sensor_range_cells),
      cell_(world.start().cell),
      heading_(world.start().heading),
      visits_(world.width(), world.height(), 0) {
  description_.length_unit = "cell";
  description_.body_diameter = 1.0;
  description_.sensors = stencil_.Specs();
  visits_[cell_] = 1;  // the start cell counts once
}

void SimRobot::Sense(std::vector<RangeReading>* readings) {
  SenseSectors(world_.obstacles(), stencil_, cell_, heading_, readings);
}

Pose2d SimRobot::Odometry() const {
  const CellIndex s = world_.start().cell;
  const double a0 = HeadingAngle(world_.start().heading);
  const double dx = cell_.i - s.i, dy = cell_.j - s.j;
  const double c = std::round(std::cos(a0)), n = std::round(std::sin(a0));
  return Pose2d{dx * c + dy * n, -dx * n + dy * c,
                WrapAngle(HeadingAngle(heading_) - a0)};
}

MotionOutcome SimRobot::Forward(double distance) {
  ++counters_.commands;
  const long long cells = std::max(1LL, std::llround(distance));
  const CellIndex step = HeadingStep(heading_);
  MotionOutcome outcome;
  last_bumped_ = false;
  for (long long k = 0; k < cells; ++k) {
    const CellIndex next{cell_.i + step.i, cell_.j + step.j};
    if (!world_.IsStandable(next)) {
      ++counters_.bumps;
      last_bumped_ = true;
      outcome.bumped = true;
      break;
    }
    cell_ = next;
    ++visits_[cell_];
    ++counters_.forward_moves;
    outcome.achieved += 1.0;
  }
  return outcome;
}

MotionOutcome SimRobot::TurnLeft() {
  ++counters_.commands;
  ++counters_.turns;
  heading_ = TurnedLeft(heading_);
  last_bumped_ = false;
  return {std::numbers::pi / 2, false};
}

MotionOutcome SimRobot::TurnRight() {
  ++counters_.commands;
  ++counters_.turns;
  heading_ = TurnedRight(heading_);
  last_bumped_ = false;
  return {-std::numbers::pi / 2, false};
}

}  // namespace topocover
