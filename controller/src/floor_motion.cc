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
        done = FollowContour(robot, c, wall);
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
      CloseIn(robot, c);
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

int FloorMotion::ContourSide(const Move& move, const MotionContext& c) const {
  // A next-strip move from a strip end closed in on a wall: the wall lies along the
  // heading the robot closed in on, now to one side.
  if (!options_.follow_side_walls || move.behaviour != ControllerBehaviour::kNextStrip ||
      c.pose.dir % 2 == 0 || !c.lattice.fixed_row || !contour_end_)
    return 0;
  const int rel = ((c.lattice.fixed_row_heading - c.pose.dir) % 4 + 4) % 4;
  return rel == 1 ? 1 : rel == 3 ? -1 : 0;
}

double FloorMotion::Depth(const Robot& robot, const MotionContext& c) {
  const Pose2d at = robot.Odometry();
  const Point2d centre = c.lattice.CentreOf(c.pose.cell);
  const CellIndex in = DirStep(c.lattice.fixed_row_heading);
  return (at.x - centre.x) * in.i + (at.y - centre.y) * in.j;
}

StripMotion::Executed FloorMotion::FollowContour(Robot& robot, MotionContext& c,
                                                 int side) {
  // Along the wall's contour to the next strip: the side sensor keeps the body the
  // gap from the wall, towards it where it falls back (up to half a strip step),
  // away from it where it closes in; the wedge between two strip ends at a wall at
  // an angle to the strips is swept on the way.
  // Towards the wall no farther than 0.9 strip steps past the row's centre line, as
  // a close-in goes.
  // Only along a wall the side sensor sees beside the robot at the start, within
  // 0.3 strip steps of the gap: elsewhere the move is a plain one.
  CellLattice::Offsets o = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, side);
  std::vector<RangeReading> now;
  robot.Sense(&now);
  const std::optional<double> wall = floor::NearestBeside(c.sensors, now, side);
  ++c.commands;
  if (!wall ||
      floor::RoomBefore(c.body, *wall, options_.approach_gap) > 0.3 * c.lattice.step())
    return Executed::CellMove(robot.Forward(c.lattice.MoveLength(o.along)));
  ++summary_.contour_moves;
  const double toward =
      std::clamp(0.9 * c.lattice.step() - Depth(robot, c), 0.0, 0.5 * c.lattice.step());
  const MotionOutcome along = robot.FollowWall(c.lattice.MoveLength(o.along), side,
                                               options_.approach_gap, toward);
  if (!along.bumped) return Executed::CellMove(along);
  // The wall turns across the way (a corner, or it closes in faster than the robot
  // can steer away): back onto the row's centre line, then on to the next cell's
  // centre as on the grid.
  ++summary_.contour_contacts;
  const double depth = Depth(robot, c);
  if (depth > 0.02 * c.lattice.step()) MoveSideways(robot, c, -side, depth);
  c.lattice.fixed_row.reset();
  o = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, side);
  if (!(o.along > 0.02 * c.lattice.step())) return Executed::CellMove({});
  ++c.commands;
  return Executed::CellMove(robot.Forward(o.along));
}

}  // namespace topocover
