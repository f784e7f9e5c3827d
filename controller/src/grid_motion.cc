#include "topocover/controller/strip_motion.h"

namespace topocover {

void MotionContext::QueueFace(int dir, ControllerBehaviour behaviour) {
  const int diff = ((dir - planned.dir) % 4 + 4) % 4;
  if (diff == 1) {
    queue.push_back({MoveKind::kTurnLeft, behaviour});
  } else if (diff == 3) {
    queue.push_back({MoveKind::kTurnRight, behaviour});
  } else if (diff == 2) {
    queue.push_back({MoveKind::kTurnLeft, behaviour});
    queue.push_back({MoveKind::kTurnLeft, behaviour});
  }
  planned.dir = dir;
}

StripMotion::Executed GridMotion::Execute(Robot& robot, const Move& move,
                                          MotionContext& c) {
  switch (move.kind) {
    case MoveKind::kTurnLeft:
      return Executed::Turn(robot.TurnLeft());
    case MoveKind::kTurnRight:
      return Executed::Turn(robot.TurnRight());
    case MoveKind::kForward: {
      // To the centre of the next map cell as odometry sees it, so that the small
      // errors of a real robot's moves do not add up.
      const double along = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, 1).along;
      return Executed::CellMove(robot.Forward(c.lattice.MoveLength(along)));
    }
    default:
      // The grid's hooks queue no other move.
      return Executed::Failure(
          "the grid motion was given a move it has not (internal error)");
  }
}

}  // namespace topocover
