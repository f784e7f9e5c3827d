// FloorMotion: its options, the dispatch of its moves, and the moves its concerns
// share (sideways steps, backing out).
#include "topocover/controller/floor_motion.h"

#include "floor_sensing.h"

#include <algorithm>
#include <cmath>

namespace topocover {

bool FloorMotionOptions::IsValid(std::string* error) const {
  if (!(wall_gap >= 0.0) || !std::isfinite(wall_gap)) {
    if (error) *error = "the wall gap must be a non-negative length";
    return false;
  }
  if (!(approach_gap >= 0.0) || !std::isfinite(approach_gap) ||
      !(round_approach_gap >= 0.0) || !std::isfinite(round_approach_gap)) {
    if (error) *error = "the approach gaps must be non-negative lengths";
    return false;
  }
  if (!(bypass_shift > 0.0 && bypass_shift <= 0.5) || bypass_cells < 1) {
    if (error)
      *error = "the bypass shift must be in (0, 0.5] strip steps, its cells at least 1";
    return false;
  }
  return true;
}

FloorMotion::FloorMotion(const FloorMotionOptions& options) : options_(options) {}

void FloorMotion::QueueStart(MotionContext& c) {
  // The start's own strip: first sideways onto the line the lattice was laid on
  // (towards the wall beside the start), then, with a wall behind the start, the
  // floor between it and the start cell (the strip runs ahead from the start and
  // never comes back to it).
  if (anchored_)
    c.queue.push_back(
        {MoveKind::kBackToLine, ControllerBehaviour::kForward, c.host->SweepSide()});
  if (!options_.approach_obstacles) return;
  const CellIndex step = DirStep(c.pose.dir);
  if (c.belief->State({c.pose.cell.i - step.i, c.pose.cell.j - step.j}) !=
      CellState::kObstacle)
    return;
  for (MoveKind m : {MoveKind::kTurnLeft, MoveKind::kTurnLeft, MoveKind::kCloseIn,
                     MoveKind::kTurnRight, MoveKind::kTurnRight})
    c.queue.push_back({m, ControllerBehaviour::kForward});
}

StripMotion::Executed FloorMotion::Execute(Robot& robot, const Move& move,
                                           MotionContext& c) {
  switch (move.kind) {
    case MoveKind::kTurnLeft:
    case MoveKind::kTurnRight:
      return grid_.Execute(robot, move, c);
    case MoveKind::kForward:
    case MoveKind::kFollowWall: {
      Executed done;
      if (move.kind == MoveKind::kFollowWall) {
        done = Executed::CellMove(FollowWall(robot, c, move.side));
      } else if (const int wall = ContourSide(move, c); wall != 0) {
        done = FollowContour(robot, move, c, wall);
      } else {
        // Along the strips, back onto the cells' centre line first if a wall
        // followed before left the robot off it (steering back over the move would
        // leave a wedge between this strip and the last); then as on the grid.
        if (c.pose.dir % 2 == 0) SidestepTowardLine(robot, c, 0.0);
        done = grid_.Execute(robot, move, c);
      }
      if (c.pose.dir % 2 == 0) c.lattice.fixed_row.reset();  // moved along the strips
      return done;
    }
    case MoveKind::kCloseIn:
      CloseIn(robot, c, move.flank_needed);
      break;
    case MoveKind::kBackToCellCentre:
      BackToCellCentre(robot, c);
      break;
    case MoveKind::kBypass:
      Bypass(robot, c, move.side);
      break;
    case MoveKind::kShiftAcross:
      ShiftAcross(robot, c, move.side, move.distance);
      break;
    case MoveKind::kBandMove:
      BandMove(robot, c, move.side);
      break;
    case MoveKind::kBackToLine:
      BackToLine(robot, c, move.side);
      break;
    case MoveKind::kJoinAlongWall:
      JoinAlongWall(robot, move, c);
      break;
  }
  return Executed::Complete();
}

void FloorMotion::MoveSideways(Robot& robot, MotionContext& c, int toward,
                               double distance, std::optional<double> keep_gap) {
  c.commands += 3;
  toward > 0 ? robot.TurnLeft() : robot.TurnRight();
  if (keep_gap) {
    std::vector<RangeReading> turned;
    robot.Sense(&turned);
    if (const std::optional<double> ahead =
            floor::NearestSeen(c.sensors, turned, floor::LooksAhead))
      distance =
          std::min(distance, std::max(0.0, floor::RoomBefore(c.body, *ahead, *keep_gap)));
  }
  if (distance > 0) robot.Forward(distance);  // a contact stop ends it early
  toward > 0 ? robot.TurnRight() : robot.TurnLeft();
}

bool FloorMotion::SidestepTowardLine(Robot& robot, MotionContext& c,
                                     double allowed_left) {
  if (c.lattice.fixed_column) return false;  // a band pass holds its own offset
  const double left = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, 1).across;
  // Allowed: between the line and `allowed_left` (+ left of it, - right).
  const double lo = std::min(0.0, allowed_left), hi = std::max(0.0, allowed_left);
  const double excess = left > hi ? left - hi : left < lo ? left - lo : 0.0;
  if (std::abs(excess) <= 0.1 * c.lattice.step()) return false;
  MoveSideways(robot, c, excess > 0 ? -1 : 1, std::abs(excess));
  return true;
}

void FloorMotion::BackOut(Robot& robot, MotionContext& c, double distance) {
  robot.TurnLeft();
  robot.TurnLeft();
  if (distance > 0) robot.Forward(distance);
  robot.TurnLeft();
  robot.TurnLeft();
  c.commands += distance > 0 ? 5 : 4;
}

}  // namespace topocover
