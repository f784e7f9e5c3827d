// FloorMotion, wall following: along a strip with an obstacle in the map cells
// beside it, the robot follows it with its side sensors and sweeps the floor
// between the strip and the obstacle.
#include "topocover/controller/floor_motion.h"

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

}  // namespace topocover
