// FloorMotion, bypass: an obstacle that lies to one side of a strip's line (a post,
// a pillar, a box's corner) passed on the other side, the strip going on beyond it.
#include "topocover/controller/floor_motion.h"

#include "floor_sensing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace topocover {

int FloorMotion::BypassSide(const MotionContext& c, CellIndex next) const {
  const double dx = c.lattice.step();
  if (c.strip.dir == 0 || c.lattice.fixed_column || c.lattice.fixed_row || c.off_centre)
    return 0;
  if (c.belief->State(next) != CellState::kObstacle) return 0;
  // Something to go on to within reach: past the obstacle, a cell of the strip's
  // column not known blocked, not covered.
  const CellIndex step = DirStep(c.pose.dir);
  CellIndex beyond = next;
  for (int k = 1;
       k < options_.bypass_cells && c.belief->State(beyond) == CellState::kObstacle;
       ++k) {
    beyond = {beyond.i + step.i, beyond.j + step.j};
  }
  if (c.belief->State(beyond) == CellState::kObstacle || c.belief->Visits(beyond) > 0)
    return 0;
  // ... and within this cell of the decomposition: the column the sweep came from
  // not left uncovered beside it (the strip would end there at a merge).
  if (c.belief->IsSafeUnvisited({beyond.i, beyond.j - c.host->SweepSide()})) return 0;
  // What the forward sensors ([0] the left one, [1] the right) and the 45 degree
  // ones see on each side of the strip's line.
  std::optional<double> fwd[2], diag[2];
  for (int s : {0, 1}) {
    const double sign = s == 0 ? 1.0 : -1.0;
    fwd[s] = floor::NearestSeen(c.sensors, c.readings, [sign](const RangeSensorSpec& r) {
      return floor::LooksAhead(r) && sign * r.offset_left > 0;
    });
    diag[s] = floor::NearestSeen(c.sensors, c.readings, [sign](const RangeSensorSpec& r) {
      return sign * r.bearing_rad > 0.2 && sign * r.bearing_rad < 0.3 * std::numbers::pi;
    });
  }
  // What blocks the strip is ahead, not against the robot already.
  if (!fwd[0] && !fwd[1]) return 0;
  for (const auto* n : {&fwd[0], &fwd[1], &diag[0], &diag[1]}) {
    if (*n && floor::RoomBefore(c.body, **n, options_.wall_gap) < 0.0) return 0;
  }
  for (int side : {1, -1}) {
    const int s = side > 0 ? 0 : 1, o = 1 - s;
    // Seen on the other side; on this one, not by the 45 degree sensor, and by the
    // forward one not at all or farther by 0.1 strip steps (a face across the
    // strip both forward sensors see alike, and the 45 degree ones too).
    if (!fwd[o] && !diag[o]) continue;
    if (diag[s] || (fwd[s] && (!fwd[o] || *fwd[s] <= *fwd[o] + 0.1 * dx))) continue;
    // Ahead, not also beside (a wall the strip meets at a slant runs on beside it).
    if (floor::NearestBeside(c.sensors, c.readings, -side)) continue;
    // Room beside for the step across, by the side sensors (the map cell beside
    // may hold a wall the body, half a step over, does not reach).
    const std::optional<double> beside =
        floor::NearestBeside(c.sensors, c.readings, side);
    if (beside && floor::RoomBefore(c.body, *beside,
                                    options_.bypass_shift * dx + options_.wall_gap) < 0.0)
      continue;
    return side;
  }
  return 0;
}

void FloorMotion::Bypass(Robot& robot, MotionContext& c, int side) {
  const double dx = c.lattice.step();
  const CellIndex start = c.pose.cell;
  const double shift = options_.bypass_shift * dx;
  std::vector<RangeReading> now;
  // The next cell on along this line: the forward sensors see nothing in `now`.
  auto ahead_clear = [&] {
    return !floor::NearestSeen(c.sensors, now, floor::LooksAhead);
  };
  // Back onto the line, sideways towards the obstacle's side, if what the front
  // half sees once turned that way leaves room for it (`force`: regardless; the
  // move's own contact stop ends it early).
  auto back_to_line = [&](bool force) {
    const double off = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, side).across;
    if (off > 0.02 * dx) {
      ++c.commands;
      side > 0 ? robot.TurnRight() : robot.TurnLeft();
      // Its own readings: `now` keeps those taken facing along the strip.
      std::vector<RangeReading> turned;
      robot.Sense(&turned);
      const std::optional<double> room =
          floor::RoomAhead(c.sensors, turned, c.body, nullptr);
      const bool clear = !room || *room - options_.round_approach_gap >= off;
      if (!clear && !force) {
        ++c.commands;
        side > 0 ? robot.TurnLeft() : robot.TurnRight();
        return false;
      }
      c.commands += 2;
      robot.Forward(off);
      side > 0 ? robot.TurnLeft() : robot.TurnRight();
    }
    c.lattice.fixed_column.reset();
    c.pose = c.lattice.PoseOf(robot.Odometry());
    c.host->Sense(robot);
    return true;
  };

  ++summary_.bypasses;
  c.host->Note(ControllerBehaviour::kWallFollow,
               side > 0 ? "bypass: past the obstacle on the left"
                        : "bypass: past the obstacle on the right");
  c.lattice.fixed_column = start.j;
  MoveSideways(robot, c, side, shift);
  robot.Sense(&now);
  int passed = 0;
  bool back = false;
  while (passed < options_.bypass_cells && ahead_clear()) {
    // A cell on, the obstacle on the other side followed: never nearer it than
    // this line, farther if it comes within the wall gap.
    const CellLattice::Offsets o = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, -side);
    ++c.commands;
    const MotionOutcome m =
        robot.FollowWall(c.lattice.MoveLength(o.along), -side, options_.wall_gap, 0.0);
    c.pose = c.lattice.PoseOf(robot.Odometry());
    if (c.pose.cell.i != start.i + passed * DirStep(c.pose.dir).i) ++passed;
    if (m.bumped) {
      ++summary_.contacts;
      c.host->Note(c.host->CurrentBehaviour(), "contact: bypass cut short");
      break;
    }
    // Past it when the sensors on its side see nothing beside (these readings also
    // say whether the next cell on is clear).
    robot.Sense(&now);
    const bool beside =
        floor::NearestSeen(c.sensors, now, [side](const RangeSensorSpec& r) {
          return -side * r.bearing_rad > 0.2 &&
                 -side * r.bearing_rad < 0.6 * std::numbers::pi;
        }).has_value();
    if (!beside && (back = back_to_line(false))) break;
  }
  // The cells passed are the strip's, once it is back on its line past them.
  auto commit = [&] {
    const int step = DirStep(c.pose.dir).i;
    for (int k = 1; k <= passed; ++k) {
      const CellIndex cell{start.i + k * step, start.j};
      c.host->Visit(cell);
      c.strip.run.lo = std::min(c.strip.run.lo, cell.i);
      c.strip.run.hi = std::max(c.strip.run.hi, cell.i);
    }
  };
  if (back || (passed > 0 && back_to_line(false))) {
    commit();
    return;
  }
  // No way past, or none back onto the line: back along the way it went (clear),
  // then sideways onto the line where it left it; the strip ends there, as if
  // nothing had been passed.
  if (passed > 0) {
    const Pose2d at = robot.Odometry();
    const Point2d from = c.lattice.CentreOf(start);
    const CellIndex step = DirStep(c.pose.dir);
    BackOut(robot, c, std::abs((at.x - from.x) * step.i + (at.y - from.y) * step.j));
  }
  back_to_line(true);
  c.pose = c.lattice.PoseOf(robot.Odometry());
  ++summary_.bypasses_abandoned;
  c.strip.bypass_tried_at = c.pose.cell.i;
  c.host->Note(c.host->CurrentBehaviour(), "bypass: no way past, came back");
}

}  // namespace topocover
