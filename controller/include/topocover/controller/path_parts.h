// Where a run's path goes: each motion command's length, counted to the part of
// the controller's work it served (the strips, their ends, the moves between them,
// travel). A command's length is the odometry's straight line from where it began
// to where it ended (a turn in place: none; a move along a wall that steers
// sideways: its chord). docs/metrics.md, "Path by part".
#pragma once

#include "topocover/controller/coverage_log.h"
#include "topocover/controller/robot.h"
#include "topocover/controller/strip_motion.h"

#include <array>
#include <cmath>
#include <string_view>

namespace topocover {

enum class PathPart {
  kStrip,       // along a strip into a cell not visited before
  kStripAgain,  // along a strip into a cell visited before (a side driven back)
  kStripEnd,    // closing in on what ends a strip, and back to the cell's centre
  kSlideBack,   // back along a strip to where the next one starts (wall follow)
  kNextStrip,   // across to the next strip (with the contour moves along a wall)
  kJoin,        // to the next strip along the wall the strip ends step back along
  kBandPass,    // the band between a strip and the obstacle beside it
  kBypass,      // past an obstacle to one side of a strip
  kTravel,      // the travel state: to a cell left to cover
  kOther,       // anything else (the start's turns, a look at a neighbour)
};
inline constexpr int kPathPartCount = 10;
std::string_view ToString(PathPart part);

// The part a move of `kind` for `behaviour` in `state` serves; `revisit`: a move
// along the strip into a map cell visited before.
PathPart PartOf(ControllerState state, ControllerBehaviour behaviour, MoveKind kind,
                bool revisit);

// Length by part, in the robot's length unit.
struct PathBreakdown {
  std::array<double, kPathPartCount> length{};

  double& operator[](PathPart part) { return length[static_cast<int>(part)]; }
  double operator[](PathPart part) const { return length[static_cast<int>(part)]; }
  double Total() const;
};

// A Robot that passes every call on to `robot` and adds each motion command's
// length to `*into`.
class PathMeter final : public Robot {
 public:
  PathMeter(Robot& robot, double* into) : robot_(robot), into_(into) {}

  const RobotDescription& Description() const override { return robot_.Description(); }
  void Sense(std::vector<RangeReading>* readings) override { robot_.Sense(readings); }
  Pose2d Odometry() const override { return robot_.Odometry(); }
  MotionOutcome Forward(double distance) override {
    return Measured([&] { return robot_.Forward(distance); });
  }
  MotionOutcome FollowWall(double distance, int side, double gap,
                           double max_shift) override {
    return Measured([&] { return robot_.FollowWall(distance, side, gap, max_shift); });
  }
  MotionOutcome CloseIn(double distance, double gap) override {
    return Measured([&] { return robot_.CloseIn(distance, gap); });
  }
  MotionOutcome TurnLeft() override {
    return Measured([&] { return robot_.TurnLeft(); });
  }
  MotionOutcome TurnRight() override {
    return Measured([&] { return robot_.TurnRight(); });
  }
  MotionOutcome TurnBy(double radians) override {
    return Measured([&] { return robot_.TurnBy(radians); });
  }
  bool LastMoveBumped() const override { return robot_.LastMoveBumped(); }

 private:
  // Runs `command` on the robot and adds how far the odometry moved over it.
  template <typename Command>
  MotionOutcome Measured(Command command) {
    const Pose2d from = robot_.Odometry();
    const MotionOutcome outcome = command();
    const Pose2d to = robot_.Odometry();
    *into_ += std::hypot(to.x - from.x, to.y - from.y);
    return outcome;
  }

  Robot& robot_;
  double* into_;
};

}  // namespace topocover
