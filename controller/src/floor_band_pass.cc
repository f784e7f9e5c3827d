// FloorMotion, band pass: a strip with an obstacle beside it along most of its
// length leaves a band of up to a strip step between the robot's disc and the
// obstacle; the robot drives it back along the obstacle, off the strip's line, then
// returns to the line.
#include "topocover/controller/floor_motion.h"

#include "floor_sensing.h"

#include <algorithm>

namespace topocover {

bool FloorMotion::QueueStripDone(MotionContext& c) { return QueueBandPass(c); }

bool FloorMotion::QueueBandPass(MotionContext& c) {
  if (!options_.follow_side_walls || !options_.band_passes || c.strip.dir == 0 ||
      c.strip.band_passed)
    return false;
  const double dx = c.lattice.step();
  const int sweep = c.host->SweepSide();
  const CellRun& run = c.strip.run;
  const int length = run.hi - run.lo + 1;
  const int dir = c.pose.dir;
  if (length < 2 || (dir != 0 && dir != 2)) return false;
  // Either side: the obstacle the sweep ends against, or one the first strip of a
  // cell starts beside (the lattice fell where it fell); the wider band if both. The
  // obstacle must run along 60% of the strip (then the pass drives the whole strip
  // back), or along 45% of it from the end the robot stands at (then the pass drives
  // back along that stretch only).
  int side = 0;  // +1: the obstacle on the left of the robot's heading
  int cells_back = 0;
  double band = 0.1 * dx;
  const int ahead_i = DirStep(dir).i;  // along the strip, towards this end
  for (int towards : {sweep, -sweep}) {
    int walled = 0, at_end = 0;
    bool contiguous = true;
    for (int k = 0; k < length; ++k) {
      const int u = c.pose.cell.i - k * ahead_i;
      if (u < run.lo || u > run.hi) break;
      const bool obstacle =
          c.belief->State({u, run.column + towards}) == CellState::kObstacle;
      walled += obstacle ? 1 : 0;
      contiguous = contiguous && obstacle;
      at_end += contiguous ? 1 : 0;
    }
    const bool whole = walled >= 0.6 * length;
    if (!whole && (at_end < 2 || at_end < 0.45 * length)) continue;
    // The band, from the side sensor facing the obstacle at this end of the strip.
    const int s = DirStep(dir + 1).j == towards ? 1 : -1;
    const std::optional<double> wall = floor::NearestBeside(c.sensors, c.readings, s);
    if (const double w = wall ? floor::RoomBefore(c.body, *wall, options_.wall_gap) : 0.0;
        wall && w >= band) {
      band = w;
      side = s;
      cells_back = whole ? length : at_end;
    }
  }
  if (side == 0) return false;
  c.strip.band_passed = true;
  ++summary_.band_passes;
  c.host->Note(ControllerBehaviour::kWallFollow,
               "band pass along the obstacle beside the strip");
  const int back = (dir + 2) % 4;
  c.QueueFace(back, ControllerBehaviour::kWallFollow);
  c.queue.push_back({MoveKind::kShiftAcross, ControllerBehaviour::kWallFollow, -side,
                     std::min(band, 0.9 * dx)});
  const int step = DirStep(back).i;
  for (int u = c.pose.cell.i + step, k = 1; u >= run.lo && u <= run.hi && k < cells_back;
       u += step, ++k) {
    c.queue.push_back({MoveKind::kBandMove, ControllerBehaviour::kWallFollow, -side});
    c.planned.cell = {u, c.pose.cell.j};
  }
  c.queue.push_back({MoveKind::kBackToLine, ControllerBehaviour::kWallFollow, -side});
  return true;
}

void FloorMotion::ShiftAcross(Robot& robot, MotionContext& c, int side, double distance) {
  // Sideways towards the obstacle beside, keeping the column (a band pass's start:
  // straight onto the band's line rather than steering there over several cells).
  c.lattice.fixed_column = c.pose.cell.j;
  if (distance > 0.05 * c.lattice.step()) {
    // The band's width came from the side sensor; turned, the forward ones say how
    // near the obstacle is.
    MoveSideways(robot, c, side, distance,
                 options_.approach_obstacles ? std::optional<double>(options_.wall_gap)
                                             : std::nullopt);
    c.off_centre = true;
  }
  c.pose = c.lattice.PoseOf(robot.Odometry());
}

void FloorMotion::BandMove(Robot& robot, MotionContext& c, int side) {
  // Back along the strip, following the obstacle beside it past the centre line.
  const CellLattice::Offsets o = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, side);
  c.lattice.fixed_column = c.pose.cell.j;
  c.lattice.fixed_row.reset();
  ++c.commands;
  const MotionOutcome m =
      robot.FollowWall(c.lattice.MoveLength(o.along), side, options_.wall_gap,
                       0.9 * c.lattice.step() - o.across);
  c.pose = c.lattice.PoseOf(robot.Odometry());
  c.belief->AddVisit(c.pose.cell);
  c.off_centre = true;
  if (m.bumped) {
    // Something in the way: the rest of the pass is dropped, the return kept.
    ++summary_.contacts;
    while (!c.queue.empty() && c.queue.front().kind == MoveKind::kBandMove)
      c.queue.pop_front();
    c.host->Note(c.host->CurrentBehaviour(), "contact: band pass cut short");
  }
}

void FloorMotion::BackToLine(Robot& robot, MotionContext& c, int side) {
  // Sideways back onto the centre line: turn away from the obstacle, move by the
  // offset, turn back.
  const double off = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, side).across;
  if (off > 0.02 * c.lattice.step()) MoveSideways(robot, c, -side, off);
  c.lattice.fixed_column.reset();
  c.pose = c.lattice.PoseOf(robot.Odometry());
  c.off_centre = false;
  c.host->Sense(robot);
}

}  // namespace topocover
