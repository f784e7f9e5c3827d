// FloorMotion, join along the wall: from a strip end closed in on a wall at an
// angle, the robot drives straight on to the next strip's end at that wall, along
// the line through the last two strip ends there, and sweeps the wedge between
// them; the next strip starts at that end.
#include "topocover/controller/floor_motion.h"

#include "floor_sensing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace topocover {
namespace {

Point2d Unit(int dir) {
  const CellIndex s = DirStep(dir);
  return {static_cast<double>(s.i), static_cast<double>(s.j)};
}
Point2d Minus(Point2d a, Point2d b) { return Add(a, b, -1.0); }

// The turn that faces map direction `dir` from heading `theta`, in (-pi, pi].
double TurnTo(int dir, double theta) {
  return WrapAngle(dir * std::numbers::pi / 2 - theta);
}

}  // namespace

bool FloorMotion::QueueNextStripJoin(MotionContext& c, CellIndex entry) {
  if (!options_.join_along_walls || !options_.approach_obstacles || !c.turns_any_angle ||
      std::abs(entry.j - c.pose.cell.j) != 1)
    return false;
  // From a strip end closed in on a wall, or about to be (its close-in queued).
  const bool closing_in = std::any_of(c.queue.begin(), c.queue.end(), [](const Move& m) {
    return m.kind == MoveKind::kCloseIn;
  });
  if (!closing_in && !c.lattice.fixed_row) return false;
  Move join{MoveKind::kJoinAlongWall, ControllerBehaviour::kNextStrip};
  join.target = entry;
  c.queue.push_back(join);
  return true;
}

bool FloorMotion::JoinNext(const Robot& robot, MotionContext& c) {
  if (c.queue.empty() || c.queue.front().kind != MoveKind::kJoinAlongWall) return false;
  if (PlanJoin(robot, c, c.queue.front().target)) return true;
  c.queue.pop_front();
  return false;
}

void FloorMotion::RecordTouch(const Robot& robot, const MotionContext& c, double gap) {
  // Kept as where the body would stand the round approach's gap from the wall
  // (along the heading: a face closed in on is near square across).
  const Pose2d at = robot.Odometry();
  touches_[{c.pose.cell.j, c.pose.dir}] = {
      Add({at.x, at.y}, Unit(c.pose.dir), gap - options_.round_approach_gap), gap};
}

std::optional<FloorMotion::JoinPlan> FloorMotion::PlanJoin(const Robot& robot,
                                                           const MotionContext& c,
                                                           CellIndex entry) const {
  const double dx = c.lattice.step();
  const int heading = c.pose.dir;
  const CellIndex here_cell = c.pose.cell;
  const int sweep = entry.j - here_cell.j;
  const auto here = touches_.find({here_cell.j, heading});
  const auto before = touches_.find({here_cell.j - sweep, heading});
  if (heading % 2 != 0 || here == touches_.end() || before == touches_.end())
    return std::nullopt;
  const Pose2d odo = robot.Odometry();
  const Point2d p = here->second.at, q = before->second.at;
  // The strip end is where the robot stands; the one before it in the last column
  // along the same wall (not more than two strip steps away along the strips).
  const Point2d stands =
      Add({odo.x, odo.y}, Unit(heading), here->second.gap - options_.round_approach_gap);
  if (Distance(p, stands) > 0.05 * dx) return std::nullopt;
  const Point2d along = Unit(heading), across = Unit(sweep > 0 ? 1 : 3);
  const Point2d d = Minus(p, q);
  const double step_across = Dot(d, across), step_along = Dot(d, along);
  if (std::abs(step_across - dx) > 0.25 * dx || std::abs(step_along) > 2 * dx ||
      std::abs(step_along) < 0.1 * dx)
    return std::nullopt;
  JoinPlan plan;
  // On the line through the two, on the next column's centre line; held back from
  // the wall to the wall gap (the line moved across itself by the difference, along
  // the column).
  const Point2d column = c.lattice.CentreOf(entry);
  const double to_column = Dot(Minus(column, p), across);
  const Point2d touch =
      Add(Add(p, across, to_column), along, step_along * to_column / step_across);
  const double back = std::max(0.0, options_.wall_gap - options_.round_approach_gap) *
                      std::hypot(step_across, step_along) / step_across;
  plan.end = Add(touch, along, -back);
  // The next strip's end cell: where the controller enters it, or, where the wall
  // rises along the sweep, the last of the free cells on from there the end lies in
  // (the strip is driven back from it).
  const int sign = DirStep(heading).i;
  auto depth_in = [&](int row) {
    return Dot(Minus(plan.end, c.lattice.CentreOf({row, entry.j})), along);
  };
  plan.target = entry;
  if (entry.i == here_cell.i) {
    while (depth_in(plan.target.i) > 0.7 * dx) {
      const CellIndex on{plan.target.i + sign, entry.j};
      if (!c.belief->IsSafeUnvisited(on) ||
          c.belief->IsSafeUnvisited({on.i, here_cell.j}))  // nor a merge from behind
        break;
      plan.target = on;
    }
    const CellIndex beyond{plan.target.i + sign, entry.j};
    if (c.belief->IsSafeUnvisited(beyond)) return std::nullopt;  // more to drive on
  }
  // No farther than 0.9 strip steps past that cell's centre; the line neither short
  // of it by more than 0.3 nor past it by more than 1.2 (the belief holds an
  // obstacle beyond the cell that the straight way there may cross).
  const double depth = depth_in(plan.target.i);
  if (depth < -0.3 * dx || depth > 1.2 * dx) return std::nullopt;
  plan.touch = touch;
  if (depth > 0.9 * dx) {
    plan.end = Add(plan.end, along, 0.9 * dx - depth);
    plan.touch.reset();
  }
  return plan;
}

void FloorMotion::JoinAlongWall(Robot& robot, const Move& move, MotionContext& c) {
  // The moves it stands for: up to the next-strip move across.
  std::size_t replaced = 0;
  while (replaced < c.queue.size() &&
         !(c.queue[replaced].kind == MoveKind::kForward &&
           c.queue[replaced].behaviour == ControllerBehaviour::kNextStrip))
    ++replaced;
  if (replaced == c.queue.size() || !c.lattice.fixed_row) return;
  const std::optional<JoinPlan> plan = PlanJoin(robot, c, move.target);
  if (!plan) return;
  const Pose2d from = robot.Odometry();
  const double length = Distance({from.x, from.y}, plan->end);
  const double turn =
      WrapAngle(std::atan2(plan->end.y - from.y, plan->end.x - from.x) - from.theta);
  const int heading = c.pose.dir;
  ++c.commands;
  robot.TurnBy(turn);
  // Nothing the forward sensors see on the way (the wall beside it is the 45
  // degree and side sensors').
  std::vector<RangeReading> now;
  robot.Sense(&now);
  std::vector<RangeReading> ahead(now.size());
  for (std::size_t k = 0; k < now.size() && k < c.sensors.size(); ++k)
    if (floor::LooksAhead(c.sensors[k])) ahead[k] = now[k];
  if (const std::optional<double> room =
          floor::RoomAhead(c.sensors, ahead, c.body, nullptr);
      room && *room - options_.round_approach_gap < length) {
    ++c.commands;
    robot.TurnBy(TurnTo(heading, robot.Odometry().theta));
    return;
  }
  ++c.commands;
  const MotionOutcome went = robot.Forward(length);
  if (went.bumped) {
    // Back to the strip end, facing as it closed in: the plain moves from there.
    ++summary_.join_contacts;
    c.host->Note(c.host->CurrentBehaviour(), "contact: join along the wall cut short");
    c.commands += 3;
    robot.TurnBy(std::numbers::pi);
    if (went.achieved > 0) robot.Forward(went.achieved);
    robot.TurnBy(TurnTo(heading, robot.Odometry().theta));
    return;
  }
  ++summary_.joins;
  c.host->Note(ControllerBehaviour::kNextStrip, "join: along the wall to the next strip");
  c.queue.erase(c.queue.begin(), c.queue.begin() + static_cast<long>(replaced) + 1);
  // The strip's end closed in on from there, as at a strip start, up to 0.9 strip
  // steps past its cell's centre (where the wall lies beyond the line, the readings
  // say how far).
  ++c.commands;
  robot.TurnBy(TurnTo(heading, robot.Odometry().theta));
  c.pose = {plan->target, heading};
  robot.Sense(&now);
  const bool at_wall =
      ApproachInSteps(robot, c, now,
                      std::max(0.0, 0.9 * c.lattice.step() - Depth(robot, c)))
          .at_wall;
  // Where the readings did not say the wall is there, the line's point stands for it.
  if (plan->touch && !at_wall)
    touches_[{plan->target.j, heading}] = {*plan->touch, options_.round_approach_gap};
  // Back along the strip to the cell's centre (the way the strip goes on), where
  // the readings are taken: from as far off it they would be referred to it wrong.
  const int back = (heading + 2) % 4;
  ++c.commands;
  robot.TurnBy(TurnTo(back, robot.Odometry().theta));
  if (const double past = Depth(robot, c); past > 0.05 * c.lattice.step()) {
    ++c.commands;
    robot.Forward(past);
  }
  c.pose = {plan->target, back};
  c.lattice.fixed_row.reset();
  c.off_centre = false;
  contour_end_ = false;
  c.host->Visit(plan->target);
  c.host->Sense(robot);
}

}  // namespace topocover
