// FloorMotion, wall following: along a strip with an obstacle in the map cells
// beside it, the robot follows it with its side sensors and sweeps the floor
// between the strip and the obstacle; from a strip end closed in on a wall at an
// angle, the next-strip move follows that wall and sweeps the wedge between the
// two strip ends.
#include "topocover/controller/floor_motion.h"

#include "floor_sensing.h"

#include <algorithm>

namespace topocover {

void FloorMotion::QueueStripMove(MotionContext& c, CellIndex next, int heading) {
  const int wall = options_.follow_side_walls ? WallSide(c, next, heading) : 0;
  c.queue.push_back(wall != 0
                        ? Move{MoveKind::kFollowWall, ControllerBehaviour::kForward, wall}
                        : Move{MoveKind::kForward, ControllerBehaviour::kForward});
}

int FloorMotion::WallSide(const MotionContext& c, CellIndex next, int heading) const {
  // The side towards the sweep first: the obstacle the next strip would not pass.
  const int first = DirStep(heading + 1).j == c.host->SweepSide() ? 1 : -1;
  // Beside the next cell, or beside this one and not known to end there (the
  // forward sensors do not reach the next cell's side).
  const CellIndex here{next.i - DirStep(heading).i, next.j - DirStep(heading).j};
  for (int side : {first, -first}) {
    const CellIndex n = DirStep(heading + (side > 0 ? 1 : 3));
    const CellState beside_next = c.belief->State({next.i + n.i, next.j + n.j});
    const CellState beside_here = c.belief->State({here.i + n.i, here.j + n.j});
    if (beside_next == CellState::kObstacle ||
        (beside_here == CellState::kObstacle && beside_next != CellState::kFree)) {
      return side;
    }
  }
  return 0;
}

MotionOutcome FloorMotion::FollowWall(Robot& robot, MotionContext& c, int side) {
  // As a forward move, with the obstacle beside followed. The robot comes to its
  // cells' centre line (or to the gap, if the obstacle is nearer); it goes past the
  // line towards the obstacle, up to 0.45 strip steps, only when the cell on the
  // other side is blocked too: elsewhere the next strip over would leave uncovered
  // what it gained.
  const double dx = c.lattice.step();
  CellLattice::Offsets o = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, side);
  const CellIndex step = DirStep(c.pose.dir);
  const CellIndex across = DirStep(c.pose.dir + (side > 0 ? 1 : 3));
  const bool other_blocked =
      c.belief->State({c.pose.cell.i + step.i - across.i,
                       c.pose.cell.j + step.j - across.j}) == CellState::kObstacle;
  const double limit = other_blocked ? 0.45 * dx : 0.0;
  ++summary_.wall_follows;
  if (c.pose.dir % 2 == 0 && SidestepTowardLine(robot, c, side * limit)) {
    o = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, side);
  }
  return robot.FollowWall(c.lattice.MoveLength(o.along), side, options_.wall_gap,
                          limit - o.across);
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
  // A cell step less the way on to the next cell's centre along that heading.
  const MapPose closed_in{c.pose.cell, c.lattice.fixed_row_heading};
  return c.lattice.step() - c.lattice.OffsetsFrom(robot.Odometry(), closed_in, 1).along;
}

StripMotion::Executed FloorMotion::FollowContour(Robot& robot, const Move& move,
                                                 MotionContext& c, int side) {
  // Along the wall's contour to the next strip, so the wedge between two strip ends
  // at a wall at an angle to the strips is swept on the way: the side sensor keeps
  // the body the gap from the wall, towards it where it falls back (up to half a
  // strip step, and no farther than 0.9 strip steps past the row's centre line, as
  // a close-in goes), away from it where it closes in. Only along a wall the side
  // sensor sees beside the robot at the start, within 0.3 strip steps of the gap;
  // elsewhere the move is a plain one.
  std::vector<RangeReading> now;
  robot.Sense(&now);
  const std::optional<double> wall = floor::NearestBeside(c.sensors, now, side);
  if (!wall ||
      floor::RoomBefore(c.body, *wall, options_.approach_gap) > 0.3 * c.lattice.step())
    return grid_.Execute(robot, move, c);
  ++summary_.contour_moves;
  CellLattice::Offsets o = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, side);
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
