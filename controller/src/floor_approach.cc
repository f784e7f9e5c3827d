// FloorMotion, approach: a strip end closed in on. A face across the strip (both
// forward sensors see it alike) is crept up to and the robot turns there; a post or
// a corner is approached as near as the front half's sensors allow, and the robot
// comes back to its cell's centre unless its next move runs along it.
#include "topocover/controller/floor_motion.h"

#include "floor_sensing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace topocover {
namespace {

int AlongDir(int sign) { return sign > 0 ? 0 : 2; }

}  // namespace

void FloorMotion::QueueStripStart(MotionContext& c, int up, int down, bool after_travel) {
  // A strip begun at its cell's centre (after a travel, or by a next-strip move that
  // did not set out from a strip end closed in on: the robot stands on its cells'
  // lines) beside an obstacle it will not drive towards: the floor between them is
  // swept first, as at the strip's other end. Not when there is nothing to drive
  // after a next-strip move: the next move is sideways, to the next strip, and would
  // set out off the row's line.
  if (!options_.approach_obstacles || c.lattice.fixed_row || c.lattice.fixed_column ||
      (!after_travel && up + down == 0))
    return;
  for (int end : {-1, 1}) {
    if ((end == 1 ? up : down) > 0 ||
        c.belief->State({c.pose.cell.i + end, c.pose.cell.j}) != CellState::kObstacle)
      continue;
    c.QueueFace(AlongDir(end), ControllerBehaviour::kForward);
    // Come from the side, the robot may stand in a gap beside the end of a wall that
    // runs away along the strip, seen edge on: the forward sensors see its face
    // farther on, no field reaches its end beside the body's front.
    Move close_in{MoveKind::kCloseIn, ControllerBehaviour::kForward};
    close_in.flank_needed = !after_travel;
    c.queue.push_back(close_in);
    break;
  }
}

bool FloorMotion::QueueStripEnd(MotionContext& c, CellIndex next) {
  if (options_.bypass_obstacles && c.planned == c.pose &&
      c.pose.dir == AlongDir(c.strip.dir) && c.strip.bypass_tried_at != c.pose.cell.i) {
    // The readings are the robot's, facing along the strip: pass the obstacle on
    // the side it leaves free (the strip goes on), or come back and end it here.
    if (const int side = BypassSide(c, next); side != 0) {
      c.queue.push_back({MoveKind::kBypass, ControllerBehaviour::kWallFollow, side});
      return true;
    }
  }
  if (options_.approach_obstacles && c.planned.cell == c.pose.cell &&
      c.belief->State(next) != CellState::kFree && c.belief->Visits(next) == 0) {
    c.QueueFace(AlongDir(c.strip.dir), ControllerBehaviour::kForward);
    c.queue.push_back({MoveKind::kCloseIn, ControllerBehaviour::kForward});
  }
  return false;
}

bool FloorMotion::QueueLeaveStrip(MotionContext& c) {
  // Nothing to drive along this column, and the robot stands off its cell's centre
  // where it closed in on a wall: out to the centre first, or the next strip move
  // would leave the cell's middle unswept.
  if (!c.lattice.fixed_row) return false;
  c.QueueFace((c.lattice.fixed_row_heading + 2) % 4, ControllerBehaviour::kForward);
  c.queue.push_back({MoveKind::kBackToCellCentre, ControllerBehaviour::kForward});
  return true;
}

bool FloorMotion::QueueAfterContact(MotionContext& c) {
  // Stopped on the way to the next strip from where the strip end was closed in on
  // (up to 0.9 strip steps past the row's centre line): the move swept floor beside
  // the map's cells, where a corner or a wall's end the sensors did not see may
  // stand in a cell held free. Back to the line and the move again from there, once
  // from that cell; stopped from the line too, the cell ahead is blocked.
  if (!c.off_centre || !c.lattice.fixed_row || retried_from_ == c.pose) return false;
  retried_from_ = c.pose;
  ++summary_.off_line_contacts;
  c.QueueFace((c.lattice.fixed_row_heading + 2) % 4, ControllerBehaviour::kForward);
  c.queue.push_back({MoveKind::kBackToCellCentre, ControllerBehaviour::kForward});
  return true;
}

void FloorMotion::CloseIn(Robot& robot, MotionContext& c, bool flank_needed) {
  // The obstacle straight ahead, as the forward sensors saw it: only a face that
  // every forward sensor sees at about one distance (a wall across the strip), not
  // a corner or a post that one of them catches.
  const double dx = c.lattice.step();
  std::optional<double> ahead, farthest;
  bool all_see = true;
  for (std::size_t k = 0; k < c.sensors.size() && k < c.readings.size(); ++k) {
    if (std::abs(c.sensors[k].bearing_rad) >= 0.2) continue;
    if (!c.readings[k].distance) {
      all_see = false;
      continue;
    }
    const double r = *c.readings[k].distance;
    ahead = ahead ? std::min(*ahead, r) : r;
    farthest = farthest ? std::max(*farthest, r) : r;
  }
  const bool face = all_see && ahead && *farthest - *ahead <= 0.15 * dx;
  ++c.commands;
  if (face) {
    // Up to 0.9 strip steps: past the cell's half the robot still counts as
    // standing in it (the fixed row) until it moves along the strips again.
    const double go =
        std::min(floor::RoomBefore(c.body, *ahead, options_.approach_gap), 0.9 * dx);
    if (!(go > 0.02 * dx)) {
      RecordTouch(robot, c, options_.approach_gap);  // at the gap already
    } else {
      ++summary_.approaches;
      c.lattice.fixed_row = c.pose.cell.i;
      c.lattice.fixed_row_heading = c.pose.dir;
      contour_end_ = !SquareAcross(c, *ahead);
      // A contact stop ends it early.
      const MotionOutcome in = robot.CloseIn(go, options_.approach_gap);
      c.off_centre = true;
      if (!in.bumped && go < 0.9 * dx) RecordTouch(robot, c, options_.approach_gap);
      JoinNext(robot, c);
    }
  } else if (options_.approach_round_obstacles &&
             !(flank_needed && !floor::FlankSeen(c.sensors, c.readings) &&
               floor::NearestSeen(c.sensors, c.readings, floor::LooksAhead))) {
    RoundApproach(robot, c);
  }
  // A join queued next sets out only from a strip end closed in on.
  if (!c.lattice.fixed_row && !c.queue.empty() &&
      c.queue.front().kind == MoveKind::kJoinAlongWall)
    c.queue.pop_front();
}

FloorMotion::Approached FloorMotion::ApproachInSteps(Robot& robot, MotionContext& c,
                                                     std::vector<RangeReading>& now,
                                                     double most) {
  const double dx = c.lattice.step();
  const double gap = options_.round_approach_gap;
  Approached a;
  // The room the readings `now` leave, worked out once for each set of them.
  std::optional<double> room = floor::ApproachRoom(c.sensors, now, c.body, gap);
  for (int k = 0; k < 4 && !a.bumped && room; ++k) {
    const double go = std::min(*room, most - a.advanced);
    if (!(go > 0.02 * dx)) break;
    ++c.commands;
    const MotionOutcome in = robot.Forward(go);
    a.advanced += in.achieved;
    a.bumped = in.bumped;
    robot.Sense(&now);
    room = floor::ApproachRoom(c.sensors, now, c.body, gap);
  }
  // Stopped by the wall, not by the cap or a contact: where the body stands `gap`
  // from it, for a join along it.
  a.at_wall = !a.bumped && room && *room <= 0.05 * dx;
  if (a.at_wall) RecordTouch(robot, c, gap);
  return a;
}

void FloorMotion::RoundApproach(Robot& robot, MotionContext& c) {
  // A wall at an angle, a post, a corner, or an obstacle the map holds ahead that
  // the sensors do not reach yet: straight on in steps, each as far as the
  // readings then leave room for (ApproachRoom), at most 0.9 strip steps in all
  // (past that the readings taken there would be referred to the cell's centre from
  // too far).
  const double dx = c.lattice.step();
  const double body_r = 0.5 * c.body;
  std::vector<RangeReading> now = c.readings;
  const double advanced = ApproachInSteps(robot, c, now, 0.9 * dx).advanced;
  if (!(advanced > 0.1 * dx)) {
    // No room worth the move: back where it stood, sensed again only if it moved.
    if (advanced > 0) {
      BackOut(robot, c, advanced);
      c.pose = c.lattice.PoseOf(robot.Odometry());
      c.host->Sense(robot);
    }
    return;
  }
  ++summary_.approaches;
  // Staying there, backed out by `back`, counted in its cell off its centre.
  auto stay = [&](double back) {
    if (back > 0) BackOut(robot, c, back);
    c.lattice.fixed_row = c.pose.cell.i;
    c.lattice.fixed_row_heading = c.pose.dir;
    contour_end_ = true;
    c.off_centre = true;
  };
  // When a join along the wall comes next: it sets out from here.
  if (JoinNext(robot, c)) {
    stay(0.0);
    return;
  }
  // Staying there, as at a wall, when the next move runs sideways (the next strip),
  // backed out only as far as that move needs to pass what the sensors on its side
  // see (a wall closing in towards that side, a round obstacle bulging there).
  if (const int side = NextMoveSide(c); side != 0) {
    double back = 0.0;
    for (std::size_t k = 0; k < c.sensors.size() && k < now.size(); ++k) {
      const double b = c.sensors[k].bearing_rad;
      if (side * b <= 0.0 || !now[k].distance) continue;
      const double x = *now[k].distance * std::cos(b),
                   y = side * *now[k].distance * std::sin(b);
      if (y > 0.0 && y < dx + body_r) back = std::max(back, body_r + 1.0 - x);
    }
    if (back < advanced - 0.1 * dx) {
      stay(back);
      return;
    }
  }
  // Else straight back out to the cell's centre.
  BackOut(robot, c, advanced);
  c.pose = c.lattice.PoseOf(robot.Odometry());
  c.host->Sense(robot);
}

void FloorMotion::BackToCellCentre(Robot& robot, MotionContext& c) {
  // Along the heading to the centre of the cell the robot counts as in.
  const double dx = c.lattice.step();
  const double d = c.lattice.OffsetsFrom(robot.Odometry(), c.pose, 1).along - dx;
  if (d > 0.05 * dx) {
    ++c.commands;
    robot.Forward(d);
  }
  c.lattice.fixed_row.reset();
  c.pose = c.lattice.PoseOf(robot.Odometry());
  c.off_centre = false;
  c.host->Sense(robot);
}

bool FloorMotion::SquareAcross(const MotionContext& c, double ahead) {
  // A face square across the strip at `ahead` is seen by each 45 degree sensor at
  // about ahead / cos(45 degrees - the field's half width). A wall at an angle is
  // nearer than that on one side and farther (or not seen) on the other; a wall
  // beside the strip's end makes one side nearer and leaves the other as it was.
  std::optional<double> left, right;
  std::optional<double> expected;
  for (std::size_t k = 0; k < c.sensors.size() && k < c.readings.size(); ++k) {
    const double b = c.sensors[k].bearing_rad;
    if (!floor::LooksDiagonally(c.sensors[k])) continue;
    (b > 0 ? left : right) = c.readings[k].distance;
    expected = ahead / std::cos(std::abs(b) - c.sensors[k].half_width_rad);
  }
  if (!expected) return true;
  auto nearer = [&](const std::optional<double>& d) { return d && *d < 0.9 * *expected; };
  auto farther = [&](const std::optional<double>& d) {
    return !d || *d > 1.1 * *expected;
  };
  return !((nearer(left) && farther(right)) || (nearer(right) && farther(left)));
}

int FloorMotion::NextMoveSide(const MotionContext& c) {
  int turns = 0;
  for (const Move& m : c.queue) {
    if (m.kind == MoveKind::kTurnLeft) {
      ++turns;
    } else if (m.kind == MoveKind::kTurnRight) {
      --turns;
    } else {
      if (m.kind != MoveKind::kForward && m.kind != MoveKind::kFollowWall) return 0;
      const int q = ((turns % 4) + 4) % 4;
      return q == 1 ? 1 : q == 3 ? -1 : 0;
    }
  }
  return 0;
}

}  // namespace topocover
