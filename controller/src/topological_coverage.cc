#include "topocover/controller/topological_coverage.h"

#include "topocover/controller/safe_path.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace topocover {
namespace {

std::uint64_t CellKey(CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.i)) << 32) |
         static_cast<std::uint32_t>(c.j);
}

// Map directions: 0 = +u, 1 = +v, 2 = -u, 3 = -v.
int AlongDir(int sign) { return sign > 0 ? 0 : 2; }
int SideDir(int sign) { return sign > 0 ? 1 : 3; }

int DirBetween(CellIndex from, CellIndex to) {
  if (to.i > from.i) return 0;
  if (to.j > from.j) return 1;
  if (to.i < from.i) return 2;
  return 3;
}

// A sensor that looks along the heading (the Khepera's two forward ones).
bool LooksAhead(const RangeSensorSpec& s) { return std::abs(s.bearing_rad) < 0.2; }

// The nearest of `readings` whose sensor `in_field` accepts; nullopt when none saw
// anything.
template <typename InField>
std::optional<double> NearestSeen(const std::vector<RangeSensorSpec>& sensors,
                                  const std::vector<RangeReading>& readings,
                                  InField in_field) {
  std::optional<double> nearest;
  for (std::size_t k = 0; k < sensors.size() && k < readings.size(); ++k) {
    if (!readings[k].distance || !in_field(sensors[k])) continue;
    nearest = nearest ? std::min(*nearest, *readings[k].distance) : *readings[k].distance;
  }
  return nearest;
}

// Turns round, drives `distance` back, turns round again: straight back out the way
// the robot came. Motion commands issued.
int BackOut(Robot& robot, double distance) {
  robot.TurnLeft();
  robot.TurnLeft();
  if (distance > 0) robot.Forward(distance);
  robot.TurnLeft();
  robot.TurnLeft();
  return distance > 0 ? 5 : 4;
}

int RunLength(const FreeSpaceBelief& belief, CellIndex from, int sign) {
  int n = 0;
  for (CellIndex c{from.i + sign, from.j}; belief.IsSafeUnvisited(c); c.i += sign) ++n;
  return n;
}

}  // namespace

std::string_view ToString(ControllerState state) {
  switch (state) {
    case ControllerState::kBoundary:
      return "boundary";
    case ControllerState::kNormal:
      return "normal";
    case ControllerState::kTravel:
      return "travel";
    case ControllerState::kDone:
      return "done";
  }
  return "?";
}

std::string_view ToString(MapEvent::Op op) {
  switch (op) {
    case MapEvent::Op::kAddNode:
      return "add node";
    case MapEvent::Op::kSetKind:
      return "set kind";
    case MapEvent::Op::kAddEdge:
      return "add edge";
    case MapEvent::Op::kRemoveEdge:
      return "remove edge";
  }
  return "?";
}

std::string_view ToString(ControllerBehaviour behaviour) {
  switch (behaviour) {
    case ControllerBehaviour::kForward:
      return "forward";
    case ControllerBehaviour::kNextStrip:
      return "next strip";
    case ControllerBehaviour::kWallFollow:
      return "wall follow";
    case ControllerBehaviour::kTurnAround:
      return "turn around";
    case ControllerBehaviour::kFaceDirection:
      return "face direction";
    case ControllerBehaviour::kChoose:
      return "choose";
    case ControllerBehaviour::kNone:
      return "none";
  }
  return "?";
}

bool TopologicalCoverageOptions::IsValid(std::string* error) const {
  if (!(strip_step >= 0.0) || !std::isfinite(strip_step)) {
    if (error) *error = "strip step must be a non-negative length (0 = body diameter)";
    return false;
  }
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
  FreeSpaceBeliefOptions belief;
  belief.clearance_cells = clearance_cells;
  belief.range_tolerance = range_tolerance;
  belief.free_views_to_clear = free_views_to_clear;
  return belief.IsValid(error);
}

TopologicalCoverage::TopologicalCoverage(const TopologicalCoverageOptions& options)
    : options_(options) {}
TopologicalCoverage::~TopologicalCoverage() = default;

PlannerStatus TopologicalCoverage::Step(Robot& robot) {
  if (!failure_.empty()) return PlannerStatus::kFailed;
  if (state_ == ControllerState::kDone) return PlannerStatus::kFinished;
  if (!started_) {
    Start(robot);
    if (!failure_.empty()) return PlannerStatus::kFailed;
  }
  for (int guard = 0; queue_.empty(); ++guard) {
    if (!failure_.empty()) return PlannerStatus::kFailed;
    if (state_ == ControllerState::kDone) return PlannerStatus::kFinished;
    if (guard > 1000) {
      failure_ = "the controller made no decision in 1000 rounds (internal error)";
      return PlannerStatus::kFailed;
    }
    Decide();
  }
  const Action action = queue_.front();
  queue_.pop_front();
  SetBehaviour(action.behaviour);
  return Execute(robot, action);
}

void TopologicalCoverage::Start(Robot& robot) {
  started_ = true;
  const RobotDescription& d = robot.Description();
  sensors_ = d.sensors;
  body_ = d.body_diameter;
  dx_ = options_.strip_step > 0.0 ? options_.strip_step : d.body_diameter;
  std::string why;
  if (!options_.IsValid(&why) || !(dx_ > 0.0)) {
    failure_ = why.empty() ? "the robot reports no body diameter" : why;
    return;
  }
  {
    FreeSpaceBeliefOptions b;
    b.cell_size = dx_;
    b.clearance_cells = options_.clearance_cells;
    b.range_tolerance =
        options_.range_tolerance > 0.0 ? options_.range_tolerance : 1e-6 * dx_;
    b.free_views_to_clear = options_.free_views_to_clear;
    belief_ = std::make_unique<FreeSpaceBelief>(d, b);
  }
  default_sweep_ = options_.sweep_right ? -1 : 1;
  const bool anchored = options_.follow_side_walls && AnchorLattice(robot);
  pose_ = PoseFromOdometry(robot);
  belief_->AssumeSafe(pose_.cell);
  belief_->AddVisit(pose_.cell);
  Sense(robot);
  // The start's own strip: first sideways onto the line the lattice was laid on
  // (towards the wall beside the start), then, with a wall behind the start, the
  // floor between it and the start cell (the strip runs ahead from the start and
  // never comes back to it).
  if (anchored)
    queue_.push_back({Act::kReturnToLine, ControllerBehaviour::kForward, default_sweep_});
  if (options_.approach_obstacles) {
    const CellIndex step = DirStep(pose_.dir);
    if (belief_->State({pose_.cell.i - step.i, pose_.cell.j - step.j}) ==
        CellState::kObstacle) {
      for (Act a : {Act::kLeft, Act::kLeft, Act::kApproach, Act::kRight, Act::kRight})
        queue_.push_back({a, ControllerBehaviour::kForward});
    }
  }
  last_node_ = NodeAtOrNew(pose_.cell, NodeKind::kJoint);
  cell_ = CellRecord{summary_.cells++};
  SetState(ControllerState::kBoundary, ControllerBehaviour::kForward, "start");
  strip_ = Strip{};
  pending_enter_ = true;
}

bool TopologicalCoverage::AnchorLattice(Robot& robot) {
  // A wall beside the start, on the side the sweep leaves behind: the strips are
  // laid so that the first one runs `wall_gap` from it (shifted by at most 0.49
  // strip steps, so the robot starts in the cell it stands in; it steps onto the
  // line before its first strip). The strips are then one body apart from the wall
  // on: nothing is left between it and the first.
  const int behind = -default_sweep_;  // +1: the left of the start heading
  robot.Sense(&readings_);
  const std::optional<double> wall = NearestBeside(behind);
  if (!wall) return false;
  const double shift = std::min(RoomBefore(*wall, options_.wall_gap), 0.49 * dx_);
  if (!(shift > 0.02 * dx_)) return false;
  const Pose2d at = robot.Odometry();
  origin_ = {at.x - behind * shift * std::sin(at.theta),
             at.y + behind * shift * std::cos(at.theta)};
  origin_.x = std::remainder(origin_.x, dx_);
  origin_.y = std::remainder(origin_.y, dx_);
  return true;
}

std::optional<double> TopologicalCoverage::RoomAhead(
    const std::vector<RangeReading>& readings, bool* ahead_seen) const {
  // Each reading is a point somewhere in its sensor's field: the worst case over the
  // field (a point beside the swept band does not count).
  const double body_r = 0.5 * body_;
  std::optional<double> room;
  for (std::size_t k = 0; k < sensors_.size() && k < readings.size(); ++k) {
    const RangeSensorSpec& spec = sensors_[k];
    if (std::abs(spec.bearing_rad) >= 0.4 * std::numbers::pi || !readings[k].distance)
      continue;
    if (ahead_seen && LooksAhead(spec)) *ahead_seen = true;
    const double r = *readings[k].distance;
    constexpr int kRays = 9;
    for (int q = 0; q < kRays; ++q) {
      const double a =
          spec.bearing_rad + spec.half_width_rad * (2.0 * q / (kRays - 1) - 1.0);
      const double lateral = r * std::sin(a);
      if (std::abs(lateral) >= body_r) continue;
      const double s = r * std::cos(a) - std::sqrt(body_r * body_r - lateral * lateral);
      room = room ? std::min(*room, s) : s;
    }
  }
  return room;
}

void TopologicalCoverage::RoundApproach(Robot& robot) {
  // How far the body can go straight on before it touches what the sensors of the
  // front half see (RoomAhead). A forward sensor must see the obstacle.
  const double body_r = 0.5 * body_;
  bool ahead_seen = false;
  const std::optional<double> room = RoomAhead(readings_, &ahead_seen);
  if (!ahead_seen || !room) return;
  const double go = std::min(*room - options_.round_approach_gap, 0.45 * dx_);
  if (!(go > 0.1 * dx_)) return;
  ++summary_.approaches;
  const MotionOutcome in = robot.Forward(go);
  // Staying there, as at a wall, when the next move runs sideways (the next strip)
  // and nothing the sensors see now lies in its way: a face ahead does not, a round
  // obstacle bulging towards that side does.
  if (const int side = NextMoveSide(); side != 0 && in.achieved > 0) {
    std::vector<RangeReading> now;
    robot.Sense(&now);
    bool clear = true;
    for (std::size_t k = 0; k < sensors_.size() && k < now.size(); ++k) {
      const double b = sensors_[k].bearing_rad;
      if (side * b <= 0.0 || !now[k].distance) continue;
      const double x = *now[k].distance * std::cos(b),
                   y = side * *now[k].distance * std::sin(b);
      if (x < body_r + 1.0 && y > 0.0 && y < dx_ + body_r) clear = false;
    }
    if (clear) {
      hold_row_ = pose_.cell.i;
      hold_dir_ = pose_.dir;
      off_centre_ = true;
      return;
    }
  }
  // Else straight back out to the cell's centre.
  commands_ += BackOut(robot, in.achieved);
  pose_ = PoseFromOdometry(robot);
  Sense(robot);
}

int TopologicalCoverage::BypassSide(CellIndex next) const {
  if (strip_.dir == 0 || hold_column_ || hold_row_ || off_centre_) return 0;
  if (belief_->State(next) != CellState::kObstacle) return 0;
  // Something to go on to within reach: past the obstacle, a cell of the strip's
  // column not known blocked, not covered.
  const CellIndex step = DirStep(pose_.dir);
  CellIndex beyond = next;
  for (int k = 1;
       k < options_.bypass_cells && belief_->State(beyond) == CellState::kObstacle; ++k) {
    beyond = {beyond.i + step.i, beyond.j + step.j};
  }
  if (belief_->State(beyond) == CellState::kObstacle || belief_->Visits(beyond) > 0)
    return 0;
  // ... and within this cell of the decomposition: the column the sweep came from
  // not left uncovered beside it (the strip would end there at a merge).
  const int sweep = cell_ ? cell_->sweep : default_sweep_;
  if (belief_->IsSafeUnvisited({beyond.i, beyond.j - sweep})) return 0;
  // What the forward sensors ([0] the left one, [1] the right) and the 45 degree
  // ones see on each side of the strip's line.
  std::optional<double> fwd[2], diag[2];
  for (int s : {0, 1}) {
    const double sign = s == 0 ? 1.0 : -1.0;
    fwd[s] = NearestSeen(sensors_, readings_, [sign](const RangeSensorSpec& r) {
      return LooksAhead(r) && sign * r.offset_left > 0;
    });
    diag[s] = NearestSeen(sensors_, readings_, [sign](const RangeSensorSpec& r) {
      return sign * r.bearing_rad > 0.2 && sign * r.bearing_rad < 0.3 * std::numbers::pi;
    });
  }
  // What blocks the strip is ahead, not against the robot already.
  if (!fwd[0] && !fwd[1]) return 0;
  for (const auto* n : {&fwd[0], &fwd[1], &diag[0], &diag[1]}) {
    if (*n && RoomBefore(**n, options_.wall_gap) < 0.0) return 0;
  }
  for (int side : {1, -1}) {
    const int s = side > 0 ? 0 : 1, o = 1 - s;
    // Seen on the other side; on this one, not by the 45 degree sensor, and by the
    // forward one not at all or farther by 0.1 strip steps (a face across the
    // strip both forward sensors see alike, and the 45 degree ones too).
    if (!fwd[o] && !diag[o]) continue;
    if (diag[s] || (fwd[s] && (!fwd[o] || *fwd[s] <= *fwd[o] + 0.1 * dx_))) continue;
    // Ahead, not also beside (a wall the strip meets at a slant runs on beside it).
    if (NearestBeside(-side)) continue;
    // Room beside for the step across, by the side sensors (the map cell beside
    // may hold a wall the body, half a step over, does not reach).
    const std::optional<double> beside = NearestBeside(side);
    if (beside &&
        RoomBefore(*beside, options_.bypass_shift * dx_ + options_.wall_gap) < 0.0)
      continue;
    return side;
  }
  return 0;
}

void TopologicalCoverage::Bypass(Robot& robot, int side) {
  const CellIndex start = pose_.cell;
  const double shift = options_.bypass_shift * dx_;
  std::vector<RangeReading> now;
  // The next cell on along this line: the forward sensors see nothing in `now`.
  auto ahead_clear = [&] { return !NearestSeen(sensors_, now, LooksAhead); };
  // Back onto the line, sideways towards the obstacle's side, if what the front
  // half sees once turned that way leaves room for it (`force`: regardless; the
  // move's own contact stop ends it early).
  auto back_to_line = [&](bool force) {
    const double off = OffsetsFrom(robot, side).across;
    if (off > 0.02 * dx_) {
      ++commands_;
      side > 0 ? robot.TurnRight() : robot.TurnLeft();
      // Its own readings: `now` keeps those taken facing along the strip.
      std::vector<RangeReading> turned;
      robot.Sense(&turned);
      const std::optional<double> room = RoomAhead(turned, nullptr);
      const bool clear = !room || *room - options_.round_approach_gap >= off;
      if (!clear && !force) {
        ++commands_;
        side > 0 ? robot.TurnLeft() : robot.TurnRight();
        return false;
      }
      commands_ += 2;
      robot.Forward(off);
      side > 0 ? robot.TurnLeft() : robot.TurnRight();
    }
    hold_column_.reset();
    pose_ = PoseFromOdometry(robot);
    Sense(robot);
    return true;
  };

  ++summary_.bypasses;
  log_.push_back({commands_, state_, ControllerBehaviour::kWallFollow,
                  side > 0 ? "bypass: past the obstacle on the left"
                           : "bypass: past the obstacle on the right"});
  hold_column_ = start.j;
  MoveSideways(robot, side, shift);
  robot.Sense(&now);
  int passed = 0;
  bool back = false;
  while (passed < options_.bypass_cells && ahead_clear()) {
    // A cell on, the obstacle on the other side followed: never nearer it than
    // this line, farther if it comes within the wall gap.
    const Offsets o = OffsetsFrom(robot, -side);
    ++commands_;
    const MotionOutcome m =
        robot.FollowWall(MoveLength(o.along), -side, options_.wall_gap, 0.0);
    pose_ = PoseFromOdometry(robot);
    if (pose_.cell.i != start.i + passed * DirStep(pose_.dir).i) ++passed;
    if (m.bumped) {
      ++summary_.contacts;
      log_.push_back({commands_, state_, behaviour_, "contact: bypass cut short"});
      break;
    }
    // Past it when the sensors on its side see nothing beside (these readings also
    // say whether the next cell on is clear).
    robot.Sense(&now);
    const bool beside = NearestSeen(sensors_, now, [side](const RangeSensorSpec& r) {
                          return -side * r.bearing_rad > 0.2 &&
                                 -side * r.bearing_rad < 0.6 * std::numbers::pi;
                        }).has_value();
    if (!beside && (back = back_to_line(false))) break;
  }
  // The cells passed are the strip's, once it is back on its line past them.
  auto commit = [&] {
    const int step = DirStep(pose_.dir).i;
    for (int k = 1; k <= passed; ++k) {
      const CellIndex c{start.i + k * step, start.j};
      belief_->AddVisit(c);
      OnVisit(c);
      strip_.run.lo = std::min(strip_.run.lo, c.i);
      strip_.run.hi = std::max(strip_.run.hi, c.i);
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
    const Point2d from = CentreOf(start);
    const CellIndex step = DirStep(pose_.dir);
    commands_ +=
        BackOut(robot, std::abs((at.x - from.x) * step.i + (at.y - from.y) * step.j));
  }
  back_to_line(true);
  pose_ = PoseFromOdometry(robot);
  ++summary_.bypasses_abandoned;
  strip_.bypass_tried_at = pose_.cell.i;
  log_.push_back({commands_, state_, behaviour_, "bypass: no way past, came back"});
}

void TopologicalCoverage::MoveSideways(Robot& robot, int toward, double distance,
                                       std::optional<double> keep_gap) {
  commands_ += 3;
  toward > 0 ? robot.TurnLeft() : robot.TurnRight();
  if (keep_gap) {
    std::vector<RangeReading> turned;
    robot.Sense(&turned);
    if (const std::optional<double> ahead = NearestSeen(sensors_, turned, LooksAhead))
      distance = std::min(distance, std::max(0.0, RoomBefore(*ahead, *keep_gap)));
  }
  if (distance > 0) robot.Forward(distance);  // a contact stop ends it early
  toward > 0 ? robot.TurnRight() : robot.TurnLeft();
}

double TopologicalCoverage::MoveLength(double along) const {
  // Odometry's distance to the next cell centre, within what a move may be (up to
  // nearly two steps after closing in on a wall).
  return std::clamp(along, 0.5 * dx_, 1.95 * dx_);
}

bool TopologicalCoverage::SidestepTowardLine(Robot& robot, double allowed_left) {
  if (hold_column_) return false;                    // a band pass holds its own offset
  const double left = OffsetsFrom(robot, 1).across;  // off the line, to the left
  // Allowed: between the line and `allowed_left` (+ left of it, - right).
  const double lo = std::min(0.0, allowed_left), hi = std::max(0.0, allowed_left);
  const double excess = left > hi ? left - hi : left < lo ? left - lo : 0.0;
  if (std::abs(excess) <= 0.1 * dx_) return false;
  MoveSideways(robot, excess > 0 ? -1 : 1, std::abs(excess));
  return true;
}

int TopologicalCoverage::NextMoveSide() const {
  int turns = 0;
  for (const Action& a : queue_) {
    if (a.act == Act::kLeft) {
      ++turns;
    } else if (a.act == Act::kRight) {
      --turns;
    } else {
      if (a.act != Act::kForward && a.act != Act::kFollowWall) return 0;
      const int q = ((turns % 4) + 4) % 4;
      return q == 1 ? 1 : q == 3 ? -1 : 0;
    }
  }
  return 0;
}

std::optional<double> TopologicalCoverage::NearestBeside(int side) const {
  return NearestSeen(sensors_, readings_, [side](const RangeSensorSpec& s) {
    return std::abs(s.bearing_rad - side * std::numbers::pi / 2) <= 0.2;
  });
}

TopologicalCoverage::Offsets TopologicalCoverage::OffsetsFrom(const Robot& robot,
                                                              int side) const {
  const Pose2d at = robot.Odometry();
  const CellIndex step = DirStep(pose_.dir);
  const CellIndex across = DirStep(pose_.dir + (side > 0 ? 1 : 3));
  const Point2d next = CentreOf({pose_.cell.i + step.i, pose_.cell.j + step.j}),
                here = CentreOf(pose_.cell);
  return {(next.x - at.x) * step.i + (next.y - at.y) * step.j,
          (at.x - here.x) * across.i + (at.y - here.y) * across.j};
}

MapPose TopologicalCoverage::PoseFromOdometry(const Robot& robot) const {
  const Pose2d p = robot.Odometry();
  const long q = std::lround(p.theta / (std::numbers::pi / 2));
  return MapPose{
      {hold_row_ ? *hold_row_ : static_cast<int>(std::lround((p.x - origin_.x) / dx_)),
       hold_column_ ? *hold_column_
                    : static_cast<int>(std::lround((p.y - origin_.y) / dx_))},
      static_cast<int>(((q % 4) + 4) % 4)};
}

void TopologicalCoverage::Sense(Robot& robot) {
  robot.Sense(&readings_);
  // Readings are referred to the centre of the robot's map cell: a robot off it
  // (a real one, by a little; one following a wall, by up to 0.45 cells) sees an
  // obstacle in a sensor's direction nearer or farther by its offset projected on
  // that direction.
  const Pose2d at = robot.Odometry();
  const Point2d centre = CentreOf(pose_.cell);
  const double ox = at.x - centre.x, oy = at.y - centre.y;
  if (ox != 0.0 || oy != 0.0) {
    for (std::size_t k = 0; k < readings_.size() && k < sensors_.size(); ++k) {
      if (!readings_[k].distance) continue;
      const double b = at.theta + sensors_[k].bearing_rad;
      readings_[k].distance =
          std::max(0.0, *readings_[k].distance + ox * std::cos(b) + oy * std::sin(b));
    }
  }
  belief_->Integrate(pose_, readings_);
}

PlannerStatus TopologicalCoverage::Execute(Robot& robot, const Action& action) {
  MotionOutcome outcome;
  switch (action.act) {
    case Act::kForward: {
      // Along the strips, back onto the cells' centre line first if a wall
      // followed before left the robot off it (steering back over the move would
      // leave a wedge between this strip and the last).
      if (pose_.dir % 2 == 0) SidestepTowardLine(robot, 0.0);
      // To the centre of the next map cell as odometry sees it, so that the
      // small errors of a real robot's moves do not add up.
      outcome = robot.Forward(MoveLength(OffsetsFrom(robot, 1).along));
      break;
    }
    case Act::kFollowWall: {
      // As a forward move, with the obstacle beside followed. The robot comes to its
      // cells' centre line (or to the gap, if the obstacle is nearer); it goes past
      // the line towards the obstacle, up to 0.45 strip steps, only when the cell on
      // the other side is blocked too: elsewhere the next strip over would leave
      // uncovered what it gained.
      Offsets o = OffsetsFrom(robot, action.side);
      const CellIndex step = DirStep(pose_.dir);
      const CellIndex side = DirStep(pose_.dir + (action.side > 0 ? 1 : 3));
      const bool other_blocked =
          belief_->State({pose_.cell.i + step.i - side.i,
                          pose_.cell.j + step.j - side.j}) == CellState::kObstacle;
      const double limit = other_blocked ? 0.45 * dx_ : 0.0;
      ++summary_.wall_follows;
      if (pose_.dir % 2 == 0 && SidestepTowardLine(robot, action.side * limit)) {
        o = OffsetsFrom(robot, action.side);
      }
      outcome = robot.FollowWall(MoveLength(o.along), action.side, options_.wall_gap,
                                 limit - o.across);
      break;
    }
    case Act::kBandMove: {
      // Back along the strip, following the obstacle beside it past the centre line.
      const Offsets o = OffsetsFrom(robot, action.side);
      hold_column_ = pose_.cell.j;
      hold_row_.reset();
      ++commands_;
      const MotionOutcome m = robot.FollowWall(MoveLength(o.along), action.side,
                                               options_.wall_gap, 0.9 * dx_ - o.across);
      pose_ = PoseFromOdometry(robot);
      belief_->AddVisit(pose_.cell);
      off_centre_ = true;
      if (m.bumped) {
        // Something in the way: the rest of the pass is dropped, the return kept.
        ++summary_.contacts;
        while (!queue_.empty() && queue_.front().act == Act::kBandMove)
          queue_.pop_front();
        log_.push_back({commands_, state_, behaviour_, "contact: band pass cut short"});
      }
      return PlannerStatus::kRunning;
    }
    case Act::kShiftAcross: {
      // Sideways towards the obstacle beside, keeping the column (a band pass's
      // start: straight onto the band's line rather than steering there over
      // several cells).
      hold_column_ = pose_.cell.j;
      if (action.distance > 0.05 * dx_) {
        // The band's width came from the side sensor; turned, the forward ones say
        // how near the obstacle is.
        MoveSideways(robot, action.side, action.distance,
                     options_.approach_obstacles
                         ? std::optional<double>(options_.wall_gap)
                         : std::nullopt);
        off_centre_ = true;
      }
      pose_ = PoseFromOdometry(robot);
      return PlannerStatus::kRunning;
    }
    case Act::kReturnToLine: {
      // Sideways back onto the centre line: turn away from the obstacle, move by the
      // offset, turn back.
      const double off = OffsetsFrom(robot, action.side).across;
      if (off > 0.02 * dx_) MoveSideways(robot, -action.side, off);
      hold_column_.reset();
      pose_ = PoseFromOdometry(robot);
      off_centre_ = false;
      Sense(robot);
      return PlannerStatus::kRunning;
    }
    case Act::kApproach: {
      // The obstacle straight ahead, as the forward sensors saw it: only a face
      // that every forward sensor sees at about one distance (a wall across the
      // strip), not a corner or a post that one of them catches.
      std::optional<double> ahead, farthest;
      bool all_see = true;
      for (std::size_t k = 0; k < sensors_.size() && k < readings_.size(); ++k) {
        if (std::abs(sensors_[k].bearing_rad) >= 0.2) continue;
        if (!readings_[k].distance) {
          all_see = false;
          continue;
        }
        const double r = *readings_[k].distance;
        ahead = ahead ? std::min(*ahead, r) : r;
        farthest = farthest ? std::max(*farthest, r) : r;
      }
      const bool face = all_see && ahead && *farthest - *ahead <= 0.15 * dx_;
      ++commands_;
      if (face) {
        // Up to 0.9 strip steps: past the cell's half the robot still counts as
        // standing in it (hold_row_) until it moves along the strips again.
        const double go = std::min(RoomBefore(*ahead, options_.approach_gap), 0.9 * dx_);
        if (go > 0.02 * dx_) {
          ++summary_.approaches;
          hold_row_ = pose_.cell.i;
          hold_dir_ = pose_.dir;
          robot.CloseIn(go, options_.approach_gap);  // a contact stop ends it early
          off_centre_ = true;
        }
      } else if (options_.approach_round_obstacles) {
        RoundApproach(robot);
      }
      return PlannerStatus::kRunning;
    }
    case Act::kCentre: {
      // Along the heading to the centre of the cell the robot counts as in.
      const double d = OffsetsFrom(robot, 1).along - dx_;
      if (d > 0.05 * dx_) {
        ++commands_;
        robot.Forward(d);
      }
      hold_row_.reset();
      pose_ = PoseFromOdometry(robot);
      off_centre_ = false;
      Sense(robot);
      return PlannerStatus::kRunning;
    }
    case Act::kBypass:
      Bypass(robot, action.side);
      return PlannerStatus::kRunning;
    case Act::kLeft:
      outcome = robot.TurnLeft();
      break;
    case Act::kRight:
      outcome = robot.TurnRight();
      break;
  }
  ++commands_;
  const bool forward = action.act == Act::kForward || action.act == Act::kFollowWall;
  if (forward && pose_.dir % 2 == 0) hold_row_.reset();  // moved along the strips
  pose_ = PoseFromOdometry(robot);
  if (forward) {
    if (outcome.bumped) {
      if (!options_.continue_after_bump) {
        failure_ = "bumped at map cell (" + std::to_string(pose_.cell.i) + ", " +
                   std::to_string(pose_.cell.j) + ") that the belief held safe";
        return PlannerStatus::kFailed;
      }
      // Stopped short: whatever stopped it is in the cell ahead of where it stands.
      ++summary_.contacts;
      const CellIndex step = DirStep(pose_.dir);
      belief_->SetState({pose_.cell.i + step.i, pose_.cell.j + step.j},
                        CellState::kObstacle);
      queue_.clear();
      planned_ = pose_;
      if (belief_->Visits(pose_.cell) == 0) {
        belief_->AddVisit(pose_.cell);
        OnVisit(pose_.cell);
      }
      log_.push_back(
          {commands_, state_, behaviour_, "contact: the cell ahead is blocked"});
      Sense(robot);
      return PlannerStatus::kRunning;
    }
    belief_->AddVisit(pose_.cell);
    OnVisit(pose_.cell);
  }
  if (forward) off_centre_ = false;
  if (!off_centre_) Sense(robot);
  return PlannerStatus::kRunning;
}

void TopologicalCoverage::SetState(ControllerState state, ControllerBehaviour behaviour,
                                   std::string note) {
  if (state == state_ && behaviour == behaviour_ && note.empty()) return;
  state_ = state;
  behaviour_ = behaviour;
  log_.push_back({commands_, state_, behaviour_, std::move(note)});
}

void TopologicalCoverage::SetBehaviour(ControllerBehaviour behaviour) {
  if (behaviour == behaviour_) return;
  behaviour_ = behaviour;
  log_.push_back({commands_, state_, behaviour_, {}});
}

void TopologicalCoverage::Decide() {
  planned_ = pose_;
  switch (state_) {
    case ControllerState::kBoundary:
    case ControllerState::kNormal:
      if (pending_enter_) {
        pending_enter_ = false;
        EnterStrip();
      }
      ContinueStrip();
      break;
    case ControllerState::kTravel:
      ContinueTravel();
      break;
    case ControllerState::kDone:
      break;
  }
}

// --- Strips ---------------------------------------------------------------------

void TopologicalCoverage::EnterStrip() {
  const bool lateral = enter_lateral_, after_travel = enter_after_travel_;
  enter_lateral_ = enter_after_travel_ = false;
  strip_ = Strip{};
  strip_.lateral = lateral;
  strip_.run = CellRun{pose_.cell.j, pose_.cell.i, pose_.cell.i};
  const int up = RunLength(*belief_, pose_.cell, +1);
  const int down = RunLength(*belief_, pose_.cell, -1);
  if (up == 0 && down == 0) {
    strip_.dir = 0;
  } else if (up > 0 && down > 0) {
    // Cover the shorter side first, then turn around: the shorter side is the one
    // passed twice.
    strip_.dir = up <= down ? 1 : -1;
    strip_.turned = false;
  } else {
    strip_.dir = up > 0 ? 1 : -1;
    strip_.turned = true;
  }
  // A strip begun at its cell's centre after a travel (not by a next-strip move
  // along the obstacle) beside an obstacle it will not drive towards: the floor
  // between them is swept first.
  if (options_.approach_obstacles && after_travel && !hold_row_ && !hold_column_) {
    for (int end : {-1, 1}) {
      if ((end == 1 ? up : down) > 0 ||
          belief_->State({pose_.cell.i + end, pose_.cell.j}) != CellState::kObstacle)
        continue;
      QueueFace(AlongDir(end), ControllerBehaviour::kForward);
      queue_.push_back({Act::kApproach, ControllerBehaviour::kForward});
      break;
    }
  }
}

void TopologicalCoverage::ContinueStrip() {
  if (strip_.band_passed) {
    OnStripComplete();
    return;
  }
  if (strip_.dir == 0 && hold_row_ && planned_ == pose_) {
    // Nothing to drive along this column, and the robot stands off its cell's
    // centre where it closed in on a wall: out to the centre first, or the next
    // strip move would leave the cell's middle unswept.
    QueueFace((hold_dir_ + 2) % 4, ControllerBehaviour::kForward);
    queue_.push_back({Act::kCentre, ControllerBehaviour::kForward});
    return;
  }
  if (strip_.dir != 0) {
    const CellIndex next{pose_.cell.i + strip_.dir, pose_.cell.j};
    const bool own = strip_.turned && next.i >= strip_.run.lo && next.i <= strip_.run.hi;
    bool go = belief_->IsSafe(next) && (belief_->Visits(next) == 0 || own);
    if (go && !own && strip_.lateral && cell_ &&
        belief_->IsSafeUnvisited({next.i, next.j - cell_->sweep})) {
      // The free space behind the strip goes on here, but the previous strip did
      // not reach it: another segment joins (a merge from uncovered space). The
      // rest of this column belongs to the cell beyond that landmark.
      if (const std::optional<CellRun> rest = RunThrough(*belief_, next.j, next.i)) {
        RegisterUncovered(*rest, strip_.run);
      }
      go = false;
    }
    if (!go && options_.bypass_obstacles && planned_ == pose_ &&
        pose_.dir == AlongDir(strip_.dir) && strip_.bypass_tried_at != pose_.cell.i) {
      // The readings are the robot's, facing along the strip: pass the obstacle on
      // the side it leaves free (the strip goes on), or come back and end it here.
      if (const int side = BypassSide(next); side != 0) {
        queue_.push_back({Act::kBypass, ControllerBehaviour::kWallFollow, side});
        return;
      }
    }
    if (!go && options_.approach_obstacles && planned_.cell == pose_.cell &&
        belief_->State(next) != CellState::kFree && belief_->Visits(next) == 0) {
      QueueFace(AlongDir(strip_.dir), ControllerBehaviour::kForward);
      queue_.push_back({Act::kApproach, ControllerBehaviour::kForward});
    }
    if (go) {
      QueueFace(AlongDir(strip_.dir), ControllerBehaviour::kForward);
      const int wall =
          options_.follow_side_walls ? WallSide(next, AlongDir(strip_.dir)) : 0;
      queue_.push_back(wall != 0
                           ? Action{Act::kFollowWall, ControllerBehaviour::kForward, wall}
                           : Action{Act::kForward, ControllerBehaviour::kForward});
      planned_.cell = next;
      strip_.run.lo = std::min(strip_.run.lo, next.i);
      strip_.run.hi = std::max(strip_.run.hi, next.i);
      return;
    }
    if (!strip_.turned) {
      strip_.turned = true;
      const CellIndex beyond{strip_.dir > 0 ? strip_.run.lo - 1 : strip_.run.hi + 1,
                             pose_.cell.j};
      if (belief_->IsSafeUnvisited(beyond)) {
        strip_.dir = -strip_.dir;
        QueueFace(AlongDir(strip_.dir), ControllerBehaviour::kTurnAround);
        return;
      }
    }
  }
  if (QueueBandPass()) return;
  OnStripComplete();
}

bool TopologicalCoverage::QueueBandPass() {
  if (!options_.follow_side_walls || !options_.band_passes || strip_.dir == 0)
    return false;
  const int sweep = cell_ ? cell_->sweep : default_sweep_;
  const CellRun& run = strip_.run;
  const int length = run.hi - run.lo + 1;
  const int dir = pose_.dir;
  if (length < 2 || (dir != 0 && dir != 2)) return false;
  // Either side: the obstacle the sweep ends against, or one the first strip of a
  // cell starts beside (the lattice fell where it fell); the wider band if both. The
  // obstacle must run along 60% of the strip (then the pass drives the whole strip
  // back), or along 45% of it from the end the robot stands at (then the pass drives
  // back along that stretch only).
  int side = 0;  // +1: the obstacle on the left of the robot's heading
  int cells_back = 0;
  double band = 0.1 * dx_;
  const int ahead_i = DirStep(dir).i;  // along the strip, towards this end
  for (int towards : {sweep, -sweep}) {
    int walled = 0, at_end = 0;
    bool contiguous = true;
    for (int k = 0; k < length; ++k) {
      const int u = pose_.cell.i - k * ahead_i;
      if (u < run.lo || u > run.hi) break;
      const bool obstacle =
          belief_->State({u, run.column + towards}) == CellState::kObstacle;
      walled += obstacle ? 1 : 0;
      contiguous = contiguous && obstacle;
      at_end += contiguous ? 1 : 0;
    }
    const bool whole = walled >= 0.6 * length;
    if (!whole && (at_end < 2 || at_end < 0.45 * length)) continue;
    // The band, from the side sensor facing the obstacle at this end of the strip.
    const int s = DirStep(dir + 1).j == towards ? 1 : -1;
    const std::optional<double> wall = NearestBeside(s);
    if (const double w = wall ? RoomBefore(*wall, options_.wall_gap) : 0.0;
        wall && w >= band) {
      band = w;
      side = s;
      cells_back = whole ? length : at_end;
    }
  }
  if (side == 0) return false;
  strip_.band_passed = true;
  ++summary_.band_passes;
  log_.push_back({commands_, state_, ControllerBehaviour::kWallFollow,
                  "band pass along the obstacle beside the strip"});
  const int back = (dir + 2) % 4;
  QueueFace(back, ControllerBehaviour::kWallFollow);
  queue_.push_back({Act::kShiftAcross, ControllerBehaviour::kWallFollow, -side,
                    std::min(band, 0.9 * dx_)});
  const int step = DirStep(back).i;
  for (int u = pose_.cell.i + step, k = 1; u >= run.lo && u <= run.hi && k < cells_back;
       u += step, ++k) {
    queue_.push_back({Act::kBandMove, ControllerBehaviour::kWallFollow, -side});
    planned_.cell = {u, pose_.cell.j};
  }
  queue_.push_back({Act::kReturnToLine, ControllerBehaviour::kWallFollow, -side});
  return true;
}

int TopologicalCoverage::WallSide(CellIndex next, int dir) const {
  // The side towards the sweep first: the obstacle the next strip would not pass.
  const int sweep = cell_ ? cell_->sweep : default_sweep_;
  const int first = DirStep(dir + 1).j == sweep ? 1 : -1;  // strips run along u
  // Beside the next cell, or beside this one and not known to end there (the
  // forward sensors do not reach the next cell's side).
  const CellIndex here{next.i - DirStep(dir).i, next.j - DirStep(dir).j};
  for (int side : {first, -first}) {
    const CellIndex n = DirStep(dir + (side > 0 ? 1 : 3));
    const CellState beside_next = belief_->State({next.i + n.i, next.j + n.j});
    const CellState beside_here = belief_->State({here.i + n.i, here.j + n.j});
    if (beside_next == CellState::kObstacle ||
        (beside_here == CellState::kObstacle && beside_next != CellState::kFree)) {
      return side;
    }
  }
  return 0;
}

void TopologicalCoverage::QueueFace(int dir, ControllerBehaviour behaviour) {
  const int diff = ((dir - planned_.dir) % 4 + 4) % 4;
  if (diff == 1) {
    queue_.push_back({Act::kLeft, behaviour});
  } else if (diff == 3) {
    queue_.push_back({Act::kRight, behaviour});
  } else if (diff == 2) {
    queue_.push_back({Act::kLeft, behaviour});
    queue_.push_back({Act::kLeft, behaviour});
  }
  planned_.dir = dir;
}

void TopologicalCoverage::QueueMoves(const std::vector<CellIndex>& cells,
                                     ControllerBehaviour behaviour) {
  for (const CellIndex& c : cells) {
    QueueFace(DirBetween(planned_.cell, c), behaviour);
    queue_.push_back({Act::kForward, behaviour});
    planned_.cell = c;
  }
}

int TopologicalCoverage::ChooseSweep(const CellRun& strip) const {
  for (int side : {default_sweep_, -default_sweep_}) {
    for (int u = strip.lo; u <= strip.hi; ++u) {
      if (belief_->IsSafeUnvisited({u, strip.column + side})) return side;
    }
  }
  return default_sweep_;
}

void TopologicalCoverage::OnStripComplete() {
  const CellRun strip = strip_.run;
  if (state_ == ControllerState::kBoundary) {
    cell_->sweep = ChooseSweep(strip);
    OpenCell(strip);
    SetState(ControllerState::kNormal, ControllerBehaviour::kNextStrip,
             "cell boundary explored");
  }
  const StripTopology topo = AnalyseStrip(*belief_, strip, cell_->sweep, pose_.cell.i);
  for (const CellRun& run : topo.back_side) RegisterUncovered(run, strip);
  for (std::size_t k = 0; k < topo.sweep_side.size(); ++k) {
    if (topo.continuation && k == *topo.continuation) continue;
    RegisterUncovered(topo.sweep_side[k], strip);
  }
  if (!topo.continuation) {
    CloseCell();
    BeginTravel();
    return;
  }
  const CellRun next = topo.sweep_side[*topo.continuation];
  const int lo = std::max(strip.lo, next.lo), hi = std::min(strip.hi, next.hi);
  const int u_entry = std::clamp(pose_.cell.i, lo, hi);
  if (u_entry != pose_.cell.i) {
    // Slide along the strip, the obstacle on the sweep side, to the opening.
    std::vector<CellIndex> slide;
    const int sign = u_entry > pose_.cell.i ? 1 : -1;
    for (int u = pose_.cell.i + sign; u != u_entry + sign; u += sign)
      slide.push_back({u, strip.column});
    QueueMoves(slide, ControllerBehaviour::kWallFollow);
  }
  QueueFace(SideDir(cell_->sweep), ControllerBehaviour::kNextStrip);
  queue_.push_back({Act::kForward, ControllerBehaviour::kNextStrip});
  planned_.cell = {u_entry, next.column};
  pending_enter_ = true;
  enter_lateral_ = true;
  if (topo.split || topo.merge) {
    if (topo.split) ++summary_.splits;
    if (topo.merge) ++summary_.merges;
    const int sweep = cell_->sweep;
    CloseCell();
    cell_ = CellRecord{summary_.cells++};
    cell_->sweep = sweep;
    SetState(ControllerState::kBoundary, ControllerBehaviour::kNextStrip,
             topo.split ? "landmark: split" : "landmark: merge");
  }
}

// --- Map ------------------------------------------------------------------------

NodeId TopologicalCoverage::NodeAtOrNew(CellIndex cell, NodeKind kind) {
  if (auto it = node_at_.find(CellKey(cell));
      it != node_at_.end() && map_.HasNode(it->second)) {
    NodeData& n = map_.node(it->second);
    // A landmark found where an uncovered node stood takes its place.
    if ((n.kind == NodeKind::kUncovered || n.kind == NodeKind::kFree) && kind != n.kind) {
      SetKind(it->second, kind);
    }
    return it->second;
  }
  NodeData data;
  data.kind = kind;
  data.cell = cell;
  data.position = {static_cast<double>(cell.i), static_cast<double>(cell.j)};
  const NodeId id = map_.AddNode(std::move(data));
  map_events_.push_back(
      {commands_, MapEvent::Op::kAddNode, map_.node(id).tag, 0, kind, EdgeKind::kOpen});
  node_at_[CellKey(cell)] = id;
  if (kind == NodeKind::kUncovered) ++live_uncovered_;
  return id;
}

void TopologicalCoverage::Connect(NodeId a, NodeId b, EdgeKind kind) {
  if (a == b || map_.FindEdge(a, b)) return;
  const CellIndex ca = map_.node(a).cell, cb = map_.node(b).cell;
  EdgeData e;
  e.kind = kind;
  // The length estimate: strips and strip steps between the ends (their city-block
  // distance), a lower bound of the route the travel state will drive.
  e.length = static_cast<double>(std::abs(ca.i - cb.i) + std::abs(ca.j - cb.j));
  e.behaviour = (kind == EdgeKind::kNorth || kind == EdgeKind::kSouth)
                    ? Behaviour::kWallFollow
                    : Behaviour::kForward;
  if (map_.AddEdge(a, b, std::move(e))) {
    map_events_.push_back({commands_, MapEvent::Op::kAddEdge, map_.node(a).tag,
                           map_.node(b).tag, NodeKind::kObstacle, kind});
  }
}

void TopologicalCoverage::RegisterUncovered(const CellRun& run, const CellRun& strip) {
  for (int u = run.lo; u <= run.hi; ++u) {
    const auto it = node_at_.find(CellKey({u, run.column}));
    if (it != node_at_.end() && map_.HasNode(it->second) &&
        map_.node(it->second).kind == NodeKind::kUncovered) {
      return;  // this region is already on the map
    }
  }
  const int lo = std::max(strip.lo, run.lo), hi = std::min(strip.hi, run.hi);
  // The joint stands on the strip beside the run, or at the strip's end nearest a
  // run that continues the strip's own column.
  const int u_joint = lo <= hi ? std::clamp(pose_.cell.i, lo, hi)
                               : (run.lo > strip.hi ? strip.hi : strip.lo);
  const NodeId joint = NodeAtOrNew({u_joint, strip.column}, NodeKind::kJoint);
  Connect(last_node_, joint,
          map_.node(last_node_).cell.j == strip.column ? EdgeKind::kVertical
                                                       : EdgeKind::kOpen);
  const NodeId a = NodeAtOrNew({run.lo, run.column}, NodeKind::kUncovered);
  const NodeId b = NodeAtOrNew({run.hi, run.column}, NodeKind::kUncovered);
  Connect(a, b, EdgeKind::kVertical);
  Connect(joint, a, EdgeKind::kOpen);
  Connect(joint, b, EdgeKind::kOpen);
}

void TopologicalCoverage::OpenCell(const CellRun& strip) {
  const NodeId lo = NodeAtOrNew({strip.lo, strip.column}, NodeKind::kObstacle);
  const NodeId hi = NodeAtOrNew({strip.hi, strip.column}, NodeKind::kObstacle);
  Connect(lo, hi, EdgeKind::kVertical);
  const CellIndex last = map_.node(last_node_).cell;
  const int to_lo = std::abs(last.i - strip.lo) + std::abs(last.j - strip.column);
  const int to_hi = std::abs(last.i - strip.hi) + std::abs(last.j - strip.column);
  Connect(last_node_, to_lo <= to_hi ? lo : hi,
          last.j == strip.column ? EdgeKind::kVertical : EdgeKind::kOpen);
  cell_->first_lo = lo;
  cell_->first_hi = hi;
  map_.node(lo).bounds_cell = map_.node(hi).bounds_cell = cell_->id;
  last_node_ = pose_.cell.i == strip.lo ? lo : hi;
}

void TopologicalCoverage::CloseCell() {
  const CellRun strip = strip_.run;
  const NodeId lo = NodeAtOrNew({strip.lo, strip.column}, NodeKind::kObstacle);
  const NodeId hi = NodeAtOrNew({strip.hi, strip.column}, NodeKind::kObstacle);
  Connect(lo, hi, EdgeKind::kVertical);
  if (cell_) {
    Connect(cell_->first_lo, lo, EdgeKind::kSouth);
    Connect(cell_->first_hi, hi, EdgeKind::kNorth);
    map_.node(lo).bounds_cell = map_.node(hi).bounds_cell = cell_->id;
  }
  const NodeId here = pose_.cell.i == strip.lo ? lo : hi;
  Connect(last_node_, here, EdgeKind::kVertical);
  last_node_ = here;
  cell_.reset();
}

void TopologicalCoverage::SetKind(NodeId id, NodeKind kind) {
  NodeData& n = map_.node(id);
  if (n.kind == kind) return;
  if (n.kind == NodeKind::kUncovered) --live_uncovered_;
  if (kind == NodeKind::kUncovered) ++live_uncovered_;
  n.kind = kind;
  map_events_.push_back(
      {commands_, MapEvent::Op::kSetKind, n.tag, 0, kind, EdgeKind::kOpen});
}

void TopologicalCoverage::OnVisit(CellIndex cell) {
  // An uncovered node stood on is free space now (a landmark made there later
  // turns it into an obstacle or joint node).
  if (const auto it = node_at_.find(CellKey(cell)); it != node_at_.end()) {
    if (map_.node(it->second).kind == NodeKind::kUncovered)
      SetKind(it->second, NodeKind::kFree);
  }
}

// --- Travel ---------------------------------------------------------------------

std::optional<CellIndex> TopologicalCoverage::NextFrontierOrViewpoint(bool* probe) {
  // Over the safe cells the robot can reach, nearest first: a safe cell never
  // stood on is a frontier; a cell beside one, never stood on, with no known
  // obstacle within clearance but some unknown cell there, may be safe, and the
  // next untried safe cell near it is where to sense it from.
  const int r = options_.clearance_cells;
  std::optional<CellIndex> found;
  belief_->VisitSafeCellsFrom(pose_.cell, [&](CellIndex p) {
    if (belief_->Visits(p) == 0) {
      found = p;
      *probe = false;
      return false;
    }
    for (int d = 0; d < 4; ++d) {
      const CellIndex step = DirStep(d);
      const CellIndex c{p.i + step.i, p.j + step.j};
      if (belief_->Visits(c) > 0 || belief_->IsSafe(c)) continue;
      bool blocked = false, unknown = false;
      for (int dj = -r; dj <= r && !blocked; ++dj) {
        for (int di = -r; di <= r; ++di) {
          const CellState st = belief_->State({c.i + di, c.j + dj});
          if (st == CellState::kObstacle) {
            blocked = true;
            break;
          }
          if (st == CellState::kUnknown) unknown = true;
        }
      }
      if (blocked || !unknown) continue;
      int best_cost = 0;
      for (int dj = -3; dj <= 3; ++dj) {
        for (int di = -3; di <= 3; ++di) {
          const CellIndex v{c.i + di, c.j + dj};
          const std::uint64_t key = CellKey(c) * 131 + CellKey(v);
          if (!belief_->IsSafe(v) || tried_viewpoints_.count(key)) continue;
          const int cost =
              std::max(std::abs(di), std::abs(dj)) * 8 + std::abs(di) + std::abs(dj);
          if (!found || cost < best_cost) {
            found = v;
            best_cost = cost;
            best_target_ = c;
          }
        }
      }
      if (found) {
        *probe = true;
        tried_viewpoints_.insert(CellKey(best_target_) * 131 + CellKey(*found));
        return false;
      }
    }
    return true;
  });
  return found;
}

void TopologicalCoverage::BeginTravel() {
  SetState(ControllerState::kTravel, ControllerBehaviour::kChoose, "search the map");
  ++summary_.travels;
  if (PlanTravel()) return;
  SetState(ControllerState::kDone, ControllerBehaviour::kNone, "no uncovered node left");
}

bool TopologicalCoverage::PlanTravel() {
  const NodeId here = NodeAtOrNew(pose_.cell, NodeKind::kJoint);
  Connect(last_node_, here, EdgeKind::kOpen);
  last_node_ = here;
  std::vector<NodeId> path;
  if (live_uncovered_ > 0) {
    path = map_.PathToNearest(here, NodeKind::kUncovered, [&](NodeId n) {
      return belief_->IsSafeUnvisited(map_.node(n).cell);
    });
  }
  if (path.empty()) {
    // Every uncovered node is gone. A last look over the belief, nearest first,
    // for a safe cell never stood on (one no landmark announced), or failing
    // that, a cell that may be safe but is not proven, to look at from closer.
    bool probe = false;
    const std::optional<CellIndex> target = NextFrontierOrViewpoint(&probe);
    if (!target) return false;
    travel_probe_ = probe;
    ++(probe ? summary_.probes : summary_.frontier_recoveries);
    const NodeId goal =
        NodeAtOrNew(*target, probe ? NodeKind::kJoint : NodeKind::kUncovered);
    Connect(here, goal, EdgeKind::kOpen);
    path = {here, goal};
  } else {
    travel_probe_ = false;
  }
  travel_path_ = std::move(path);
  travel_index_ = 1;
  return true;
}

void TopologicalCoverage::ContinueTravel() {
  const NodeId goal = travel_path_.back();
  if (travel_index_ >= travel_path_.size()) {
    // Arrived: the uncovered node becomes the start of a new cell.
    cell_ = CellRecord{summary_.cells++};
    SetState(ControllerState::kBoundary, ControllerBehaviour::kForward,
             "arrived at uncovered node " + std::to_string(map_.node(goal).tag));
    pending_enter_ = true;
    enter_after_travel_ = true;
    return;
  }
  if (!travel_probe_ && !belief_->IsSafeUnvisited(map_.node(goal).cell)) {
    BeginTravel();  // covered on the way: choose again
    return;
  }
  NodeId from = travel_path_[travel_index_ - 1];
  NodeId to = travel_path_[travel_index_];
  std::optional<std::vector<CellIndex>> route;
  if (options_.shortcut_travel && travel_index_ + 1 < travel_path_.size()) {
    // The map path is followed edge by edge, except where the belief shows a
    // direct route to the goal no longer than the rest of the path (measured by
    // the edges' lengths, lower bounds of their routes).
    const CellIndex next = map_.node(to).cell;
    double rest = std::abs(next.i - pose_.cell.i) + std::abs(next.j - pose_.cell.j);
    for (std::size_t k = travel_index_; k + 1 < travel_path_.size(); ++k) {
      const CellIndex a = map_.node(travel_path_[k]).cell,
                      b = map_.node(travel_path_[k + 1]).cell;
      rest += std::abs(a.i - b.i) + std::abs(a.j - b.j);
    }
    std::optional<std::vector<CellIndex>> direct =
        SafePath(*belief_, pose_.cell, pose_.dir, map_.node(goal).cell);
    if (direct && static_cast<double>(direct->size()) <= rest) {
      route = std::move(direct);
      to = goal;
      travel_index_ = travel_path_.size() - 1;
      ++summary_.shortcuts;
    }
  }
  if (!route) route = SafePath(*belief_, pose_.cell, pose_.dir, map_.node(to).cell);
  if (!route) {
    if (const auto e = map_.FindEdge(from, to)) {
      map_events_.push_back({commands_, MapEvent::Op::kRemoveEdge, map_.node(from).tag,
                             map_.node(to).tag, NodeKind::kObstacle, map_.edge(*e).kind});
      map_.RemoveEdge(*e);
    }
    if (++replans_ > 100000) {
      failure_ = "travel could not reach any uncovered node over known free space";
      return;
    }
    BeginTravel();
    return;
  }
  // Choose: wall follow where the edge runs along an obstacle (a north or south
  // edge), or where the route passes an obstacle at the clearance distance beside
  // the robot; forward across open space.
  const std::optional<EdgeId> edge = map_.FindEdge(from, to);
  const bool wall_edge = edge && map_.edge(*edge).behaviour == Behaviour::kWallFollow;
  SetBehaviour(ControllerBehaviour::kChoose);
  if (!route->empty()) {
    QueueFace(DirBetween(pose_.cell, route->front()),
              ControllerBehaviour::kFaceDirection);
    const int side = options_.clearance_cells + 1;
    for (const CellIndex& c : *route) {
      const int dir = DirBetween(planned_.cell, c);
      const CellIndex l = DirStep(dir + 1);
      const bool beside =
          belief_->State({c.i + side * l.i, c.j + side * l.j}) == CellState::kObstacle ||
          belief_->State({c.i - side * l.i, c.j - side * l.j}) == CellState::kObstacle;
      QueueMoves({c}, wall_edge || beside ? ControllerBehaviour::kWallFollow
                                          : ControllerBehaviour::kForward);
    }
  }
  last_node_ = to;
  ++travel_index_;
}

}  // namespace topocover
