#include "topocover/controller/path_parts.h"

#include <cmath>
#include <numeric>

namespace topocover {

std::string_view ToString(PathPart part) {
  switch (part) {
    case PathPart::kStrip:
      return "strips";
    case PathPart::kStripAgain:
      return "strips_again";
    case PathPart::kStripEnd:
      return "strip_ends";
    case PathPart::kSlideBack:
      return "slides_back";
    case PathPart::kNextStrip:
      return "next_strips";
    case PathPart::kJoin:
      return "joins";
    case PathPart::kBandPass:
      return "band_passes";
    case PathPart::kBypass:
      return "bypasses";
    case PathPart::kTravel:
      return "travel";
    case PathPart::kOther:
      return "other";
  }
  return "?";
}

PathPart PartOf(ControllerState state, ControllerBehaviour behaviour, MoveKind kind,
                bool revisit) {
  if (state == ControllerState::kTravel) return PathPart::kTravel;
  switch (kind) {
    case MoveKind::kCloseIn:
    case MoveKind::kBackToCellCentre:
      return PathPart::kStripEnd;
    case MoveKind::kJoinAlongWall:
      return PathPart::kJoin;
    case MoveKind::kShiftAcross:
    case MoveKind::kBandMove:
    case MoveKind::kBackToLine:
      return PathPart::kBandPass;
    case MoveKind::kBypass:
      return PathPart::kBypass;
    case MoveKind::kForward:
    case MoveKind::kFollowWall:
    case MoveKind::kTurnLeft:
    case MoveKind::kTurnRight:
      break;
  }
  switch (behaviour) {
    case ControllerBehaviour::kForward:
    case ControllerBehaviour::kTurnAround:
      return revisit ? PathPart::kStripAgain : PathPart::kStrip;
    case ControllerBehaviour::kWallFollow:
      return PathPart::kSlideBack;
    case ControllerBehaviour::kNextStrip:
      return PathPart::kNextStrip;
    default:
      return PathPart::kOther;
  }
}

double PathBreakdown::Total() const {
  return std::accumulate(length.begin(), length.end(), 0.0);
}

MotionOutcome PathMeter::Count(const Pose2d& from, MotionOutcome outcome) {
  const Pose2d to = robot_.Odometry();
  *into_ += std::hypot(to.x - from.x, to.y - from.y);
  return outcome;
}

MotionOutcome PathMeter::Forward(double distance) {
  const Pose2d from = robot_.Odometry();
  return Count(from, robot_.Forward(distance));
}

MotionOutcome PathMeter::FollowWall(double distance, int side, double gap,
                                    double max_shift) {
  const Pose2d from = robot_.Odometry();
  return Count(from, robot_.FollowWall(distance, side, gap, max_shift));
}

MotionOutcome PathMeter::CloseIn(double distance, double gap) {
  const Pose2d from = robot_.Odometry();
  return Count(from, robot_.CloseIn(distance, gap));
}

MotionOutcome PathMeter::TurnLeft() {
  const Pose2d from = robot_.Odometry();
  return Count(from, robot_.TurnLeft());
}

MotionOutcome PathMeter::TurnRight() {
  const Pose2d from = robot_.Odometry();
  return Count(from, robot_.TurnRight());
}

MotionOutcome PathMeter::TurnBy(double radians) {
  const Pose2d from = robot_.Odometry();
  return Count(from, robot_.TurnBy(radians));
}

}  // namespace topocover
