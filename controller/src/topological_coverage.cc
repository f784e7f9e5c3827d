// The topological controller: its states and behaviours, the strips of the slice
// decomposition and the landmarks between them. Map building is coverage_map.cc's,
// the travel state's planning travel.cc's, how the robot moves its StripMotion's.
#include "topocover/controller/topological_coverage.h"

#include "coverage_map.h"
#include "travel.h"

#include <algorithm>
#include <cmath>

namespace topocover {
namespace {

// Map directions: 0 = +u, 1 = +v, 2 = -u, 3 = -v.
int AlongDir(int sign) { return sign > 0 ? 0 : 2; }
int SideDir(int sign) { return sign > 0 ? 1 : 3; }

int DirBetween(CellIndex from, CellIndex to) {
  if (to.i > from.i) return 0;
  if (to.j > from.j) return 1;
  if (to.i < from.i) return 2;
  return 3;
}

// The column offset of the side a strip entered by a next-strip move came from (0
// for any other strip): where the free space there is uncovered beside a cell of
// the strip, the strip stops before it (a merge from uncovered space).
int BehindOffset(const StripProgress& strip, const CellRecord* cell) {
  return strip.lateral && cell ? -cell->sweep : 0;
}

// A cell of the strip beside uncovered free space on the side `behind`.
bool MergesFromBehind(const FreeSpaceBelief& belief, CellIndex c, int behind) {
  return behind != 0 && belief.IsSafeUnvisited({c.i, c.j + behind});
}

// Safe unvisited cells in a row from `from` (not counted) along `sign` * u, up to
// the first that merges from behind (a strip entered by a next-strip move ends
// there: ContinueStrip).
int RunLength(const FreeSpaceBelief& belief, CellIndex from, int sign, int behind) {
  int n = 0;
  for (CellIndex c{from.i + sign, from.j};
       belief.IsSafeUnvisited(c) && !MergesFromBehind(belief, c, behind); c.i += sign)
    ++n;
  return n;
}

// The rest of a column from `c` on, when a merge from behind ends the strip there:
// it belongs to the cell beyond that landmark, registered as uncovered.
void LeaveRestOfColumn(CoverageMap& map, const FreeSpaceBelief& belief, CellIndex c,
                       const CellRun& strip, int u) {
  if (const std::optional<CellRun> rest = RunThrough(belief, c.j, c.i))
    map.RegisterUncovered(*rest, strip, u);
}

}  // namespace

bool TopologicalCoverageOptions::IsValid(std::string* error) const {
  if (!(strip_step >= 0.0) || !std::isfinite(strip_step)) {
    if (error) *error = "strip step must be a non-negative length (0 = body diameter)";
    return false;
  }
  FreeSpaceBeliefOptions belief;
  belief.clearance_cells = clearance_cells;
  belief.range_tolerance = range_tolerance;
  belief.free_views_to_clear = free_views_to_clear;
  return belief.IsValid(error);
}

TopologicalCoverage::TopologicalCoverage(const TopologicalCoverageOptions& options,
                                         std::unique_ptr<StripMotion> motion)
    : options_(options),
      motion_(motion ? std::move(motion) : std::make_unique<GridMotion>()),
      map_(std::make_unique<CoverageMap>(&ctx_.commands)),
      travel_(std::make_unique<Travel>(options_, *map_)) {
  ctx_.host = this;
}
TopologicalCoverage::~TopologicalCoverage() = default;

const TopologicalMap& TopologicalCoverage::map() const { return map_->map(); }
const std::vector<MapEvent>& TopologicalCoverage::map_events() const {
  return map_->events();
}

PlannerStatus TopologicalCoverage::Step(Robot& robot) {
  if (!failure_.empty()) return PlannerStatus::kFailed;
  if (state_ == ControllerState::kDone) return PlannerStatus::kFinished;
  if (!started_) {
    Start(robot);
    if (!failure_.empty()) return PlannerStatus::kFailed;
  }
  for (int guard = 0; ctx_.queue.empty(); ++guard) {
    if (!failure_.empty()) return PlannerStatus::kFailed;
    if (state_ == ControllerState::kDone) return PlannerStatus::kFinished;
    if (guard > 1000) {
      failure_ = "the controller made no decision in 1000 rounds (internal error)";
      return PlannerStatus::kFailed;
    }
    Decide();
  }
  const Move move = ctx_.queue.front();
  ctx_.queue.pop_front();
  SetBehaviour(move.behaviour);
  // The move's length counts to its part; a move along into a cell visited before
  // is a strip driven again.
  bool revisit = false;
  if (move.kind == MoveKind::kForward || move.kind == MoveKind::kFollowWall) {
    const CellIndex step = DirStep(ctx_.pose.dir);
    revisit = belief_->Visits({ctx_.pose.cell.i + step.i, ctx_.pose.cell.j + step.j}) > 0;
  }
  PathMeter meter(robot,
                  &summary_.path[PartOf(state_, move.behaviour, move.kind, revisit)]);
  const StripMotion::Executed done = motion_->Execute(meter, move, ctx_);
  if (!done.failure.empty()) {
    failure_ = done.failure;
    return PlannerStatus::kFailed;
  }
  if (done.complete) return PlannerStatus::kRunning;
  return AfterMove(robot, done);
}

void TopologicalCoverage::Start(Robot& robot) {
  started_ = true;
  const RobotDescription& d = robot.Description();
  ctx_.sensors = d.sensors;
  ctx_.body = d.body_diameter;
  ctx_.turns_any_angle = d.turns_any_angle;
  const double dx = options_.strip_step > 0.0 ? options_.strip_step : d.body_diameter;
  std::string why;
  if (!options_.IsValid(&why) || !motion_->IsValid(&why) || !(dx > 0.0)) {
    failure_ = why.empty() ? "the robot reports no body diameter" : why;
    return;
  }
  ctx_.lattice = CellLattice(dx);
  FreeSpaceBeliefOptions b;
  b.cell_size = dx;
  b.clearance_cells = options_.clearance_cells;
  b.range_tolerance =
      options_.range_tolerance > 0.0 ? options_.range_tolerance : 1e-6 * dx;
  b.free_views_to_clear = options_.free_views_to_clear;
  belief_ = std::make_unique<FreeSpaceBelief>(d, b);
  ctx_.belief = belief_.get();
  default_sweep_ = options_.sweep_right ? -1 : 1;
  motion_->LayLattice(robot, ctx_);
  ctx_.pose = ctx_.lattice.PoseOf(robot.Odometry());
  belief_->AssumeSafe(ctx_.pose.cell);
  belief_->AddVisit(ctx_.pose.cell);
  Sense(robot);
  motion_->QueueStart(ctx_);
  map_->set_last(map_->NodeAtOrNew(ctx_.pose.cell, NodeKind::kJoint));
  cell_ = std::make_unique<CellRecord>(CellRecord{summary_.cells++});
  SetState(ControllerState::kBoundary, ControllerBehaviour::kForward, "start");
  ctx_.strip = StripProgress{};
  entry_ = StripEntry::kInPlace;
}

void TopologicalCoverage::Sense(Robot& robot) {
  robot.Sense(&ctx_.readings);
  // Readings are referred to the centre of the robot's map cell: a robot off it (a
  // real one, by a little; one following a wall, by up to 0.45 cells) sees an
  // obstacle in a sensor's direction nearer or farther by its offset projected on
  // that direction.
  const Pose2d at = robot.Odometry();
  const Point2d centre = ctx_.lattice.CentreOf(ctx_.pose.cell);
  const double ox = at.x - centre.x, oy = at.y - centre.y;
  if (ox != 0.0 || oy != 0.0) {
    for (std::size_t k = 0; k < ctx_.readings.size() && k < ctx_.sensors.size(); ++k) {
      std::optional<double>& r = ctx_.readings[k].distance;
      if (!r) continue;
      const double b = at.theta + ctx_.sensors[k].bearing_rad;
      r = std::max(0.0, *r + ox * std::cos(b) + oy * std::sin(b));
    }
  }
  belief_->Integrate(ctx_.pose, ctx_.readings);
}

void TopologicalCoverage::Visit(CellIndex cell) {
  belief_->AddVisit(cell);
  map_->OnVisit(cell);
}

void TopologicalCoverage::Note(ControllerBehaviour behaviour, std::string note) {
  log_.push_back({ctx_.commands, state_, behaviour, std::move(note)});
}

int TopologicalCoverage::SweepSide() const {
  return cell_ ? cell_->sweep : default_sweep_;
}

PlannerStatus TopologicalCoverage::AfterMove(Robot& robot,
                                             const StripMotion::Executed& done) {
  ++ctx_.commands;
  ctx_.pose = ctx_.lattice.PoseOf(robot.Odometry());
  if (done.cell_move) {
    if (done.outcome.bumped) {
      if (!options_.continue_after_bump) {
        failure_ = "bumped at map cell (" + std::to_string(ctx_.pose.cell.i) + ", " +
                   std::to_string(ctx_.pose.cell.j) + ") that the belief held safe";
        return PlannerStatus::kFailed;
      }
      // Stopped short: whatever stopped it is in the cell ahead of where it stands,
      // unless the motion says the move set out from elsewhere.
      ++summary_.contacts;
      ctx_.queue.clear();
      ctx_.planned = ctx_.pose;
      if (motion_->QueueAfterContact(ctx_)) {
        Note(behaviour_, "contact off the cell's centre line: back to it, then again");
      } else {
        const CellIndex step = DirStep(ctx_.pose.dir);
        belief_->SetState({ctx_.pose.cell.i + step.i, ctx_.pose.cell.j + step.j},
                          CellState::kObstacle);
        Note(behaviour_, "contact: the cell ahead is blocked");
      }
      if (belief_->Visits(ctx_.pose.cell) == 0) Visit(ctx_.pose.cell);
      Sense(robot);
      return PlannerStatus::kRunning;
    }
    Visit(ctx_.pose.cell);
    ctx_.off_centre = false;
  }
  if (!ctx_.off_centre) Sense(robot);
  return PlannerStatus::kRunning;
}

void TopologicalCoverage::SetState(ControllerState state, ControllerBehaviour behaviour,
                                   std::string note) {
  if (state == state_ && behaviour == behaviour_ && note.empty()) return;
  state_ = state;
  behaviour_ = behaviour;
  log_.push_back({ctx_.commands, state_, behaviour_, std::move(note)});
}

void TopologicalCoverage::SetBehaviour(ControllerBehaviour behaviour) {
  if (behaviour == behaviour_) return;
  behaviour_ = behaviour;
  log_.push_back({ctx_.commands, state_, behaviour_, {}});
}

void TopologicalCoverage::Decide() {
  ctx_.planned = ctx_.pose;
  switch (state_) {
    case ControllerState::kBoundary:
    case ControllerState::kNormal:
      if (entry_ != StripEntry::kNone) EnterStrip();
      ContinueStrip();
      break;
    case ControllerState::kTravel:
      if (plan_after_look_) {
        plan_after_look_ = false;
        PlanOrFinish();
        break;
      }
      ContinueTravel();
      break;
    case ControllerState::kDone:
      break;
  }
}

// --- Strips ---------------------------------------------------------------------

void TopologicalCoverage::EnterStrip() {
  const StripEntry entry = entry_;
  entry_ = StripEntry::kNone;
  const MapPose& pose = ctx_.pose;
  StripProgress& strip = ctx_.strip;
  strip = StripProgress{};
  strip.lateral = entry == StripEntry::kByNextStripMove;
  strip.run = CellRun{pose.cell.j, pose.cell.i, pose.cell.i};
  // Each side counted up to the merge from behind where the strip will stop: a
  // side that stops at once is not driven into and back.
  const int behind = BehindOffset(strip, cell_.get());
  const int up = RunLength(*belief_, pose.cell, +1, behind);
  const int down = RunLength(*belief_, pose.cell, -1, behind);
  for (int sign : {+1, -1}) {
    const CellIndex first{pose.cell.i + sign, pose.cell.j};
    if ((sign > 0 ? up : down) == 0 && MergesFromBehind(*belief_, first, behind))
      LeaveRestOfColumn(*map_, *belief_, first, strip.run, pose.cell.i);
  }
  if (up == 0 && down == 0) {
    strip.dir = 0;
  } else if (up > 0 && down > 0) {
    // Cover the shorter side first, then turn around: the shorter side is the one
    // passed twice.
    strip.dir = up <= down ? 1 : -1;
    strip.turned = false;
  } else {
    strip.dir = up > 0 ? 1 : -1;
    strip.turned = true;
  }
  motion_->QueueStripStart(ctx_, up, down, entry == StripEntry::kAfterTravel);
}

void TopologicalCoverage::ContinueStrip() {
  StripProgress& strip = ctx_.strip;
  const MapPose& pose = ctx_.pose;
  if (strip.band_passed) {
    OnStripComplete();
    return;
  }
  if (strip.dir == 0 && ctx_.planned == pose && motion_->QueueLeaveStrip(ctx_)) return;
  if (strip.dir != 0) {
    const CellIndex next{pose.cell.i + strip.dir, pose.cell.j};
    const bool own = strip.turned && next.i >= strip.run.lo && next.i <= strip.run.hi;
    bool go = belief_->IsSafe(next) && (belief_->Visits(next) == 0 || own);
    if (go && !own &&
        MergesFromBehind(*belief_, next, BehindOffset(strip, cell_.get()))) {
      // The free space behind the strip goes on here, but the previous strip did
      // not reach it: another segment joins (a merge from uncovered space).
      LeaveRestOfColumn(*map_, *belief_, next, strip.run, pose.cell.i);
      go = false;
    }
    if (!go && motion_->QueueStripEnd(ctx_, next)) return;
    if (go) {
      ctx_.QueueFace(AlongDir(strip.dir), ControllerBehaviour::kForward);
      motion_->QueueStripMove(ctx_, next, AlongDir(strip.dir));
      ctx_.planned.cell = next;
      strip.run.lo = std::min(strip.run.lo, next.i);
      strip.run.hi = std::max(strip.run.hi, next.i);
      return;
    }
    if (!strip.turned) {
      strip.turned = true;
      const CellIndex beyond{strip.dir > 0 ? strip.run.lo - 1 : strip.run.hi + 1,
                             pose.cell.j};
      if (belief_->IsSafeUnvisited(beyond)) {
        strip.dir = -strip.dir;
        ctx_.QueueFace(AlongDir(strip.dir), ControllerBehaviour::kTurnAround);
        return;
      }
    }
  }
  if (motion_->QueueStripDone(ctx_)) return;
  OnStripComplete();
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
  const CellRun strip = ctx_.strip.run;
  const int u = ctx_.pose.cell.i;
  if (state_ == ControllerState::kBoundary) {
    cell_->sweep = ChooseSweep(strip);
    map_->OpenCell(strip, u, *cell_);
    SetState(ControllerState::kNormal, ControllerBehaviour::kNextStrip,
             "cell boundary explored");
  }
  const StripTopology topo = AnalyseStrip(*belief_, strip, cell_->sweep, u);
  for (const CellRun& run : topo.back_side) map_->RegisterUncovered(run, strip, u);
  for (std::size_t k = 0; k < topo.sweep_side.size(); ++k) {
    if (topo.continuation && k == *topo.continuation) continue;
    map_->RegisterUncovered(topo.sweep_side[k], strip, u);
  }
  if (!topo.continuation) {
    map_->CloseCell(strip, u, cell_.get());
    cell_.reset();
    BeginTravel();
    return;
  }
  const CellRun next = topo.sweep_side[*topo.continuation];
  const int lo = std::max(strip.lo, next.lo), hi = std::min(strip.hi, next.hi);
  const int u_entry = std::clamp(u, lo, hi);
  motion_->QueueNextStripJoin(ctx_, {u_entry, next.column});
  if (u_entry != u) {
    // Slide along the strip, the obstacle on the sweep side, to the opening.
    const int sign = u_entry > u ? 1 : -1;
    for (int row = u + sign; row != u_entry + sign; row += sign) {
      ctx_.QueueFace(DirBetween(ctx_.planned.cell, {row, strip.column}),
                     ControllerBehaviour::kWallFollow);
      ctx_.queue.push_back({MoveKind::kForward, ControllerBehaviour::kWallFollow});
      ctx_.planned.cell = {row, strip.column};
    }
  }
  ctx_.QueueFace(SideDir(cell_->sweep), ControllerBehaviour::kNextStrip);
  ctx_.queue.push_back({MoveKind::kForward, ControllerBehaviour::kNextStrip});
  ctx_.planned.cell = {u_entry, next.column};
  entry_ = StripEntry::kByNextStripMove;
  if (topo.split || topo.merge) {
    if (topo.split) ++summary_.splits;
    if (topo.merge) ++summary_.merges;
    const int sweep = cell_->sweep;
    map_->CloseCell(strip, u, cell_.get());
    cell_ = std::make_unique<CellRecord>(CellRecord{summary_.cells++, sweep});
    SetState(ControllerState::kBoundary, ControllerBehaviour::kNextStrip,
             topo.split ? "landmark: split" : "landmark: merge");
  }
}

// --- Travel ---------------------------------------------------------------------

void TopologicalCoverage::BeginTravel() {
  SetState(ControllerState::kTravel, ControllerBehaviour::kChoose, "search the map");
  ++summary_.travels;
  PlanOrFinish();
}

void TopologicalCoverage::PlanOrFinish() {
  if (travel_->Plan(*belief_, ctx_.pose.cell, summary_)) return;
  // Nothing the belief can reach is left. A neighbour held blocked on readings that
  // may still clear it (a wide field names the one cell in it near the distance read,
  // where the obstacle may only pass by) is looked at straight on first: a turn costs
  // no path, and a cell cleared may open the way on, where a robot boxed in by such
  // cells would end here.
  if (LookAtClearableNeighbour()) {
    plan_after_look_ = true;
    return;
  }
  SetState(ControllerState::kDone, ControllerBehaviour::kNone, "no uncovered node left");
}

bool TopologicalCoverage::LookAtClearableNeighbour() {
  if (looked_from_ != ctx_.pose.cell) {
    looked_from_ = ctx_.pose.cell;
    looked_dirs_ = 0;
  }
  for (int d = 0; d < 4; ++d) {
    if (looked_dirs_ & (1 << d)) continue;
    looked_dirs_ |= 1 << d;
    const CellIndex step = DirStep(d);
    if (ctx_.pose.dir == d ||
        !belief_->Clearable({ctx_.pose.cell.i + step.i, ctx_.pose.cell.j + step.j}))
      continue;
    ctx_.QueueFace(d, ControllerBehaviour::kFaceDirection);
    Note(ControllerBehaviour::kFaceDirection,
         "nothing left to reach: looking at a blocked neighbour straight on");
    return true;
  }
  return false;
}

void TopologicalCoverage::ContinueTravel() {
  Travel::Leg leg = travel_->NextLeg(*belief_, ctx_.pose, summary_);
  switch (leg.kind) {
    case Travel::Leg::Kind::kArrived:
      // The uncovered node becomes the start of a new cell.
      cell_ = std::make_unique<CellRecord>(CellRecord{summary_.cells++});
      SetState(
          ControllerState::kBoundary, ControllerBehaviour::kForward,
          "arrived at uncovered node " + std::to_string(map_->node(travel_->goal()).tag));
      entry_ = StripEntry::kAfterTravel;
      return;
    case Travel::Leg::Kind::kChooseAgain:
      BeginTravel();
      return;
    case Travel::Leg::Kind::kStuck:
      failure_ = "travel could not reach any uncovered node over known free space";
      return;
    case Travel::Leg::Kind::kDrive:
      break;
  }
  SetBehaviour(ControllerBehaviour::kChoose);
  if (leg.route.empty()) return;
  ctx_.QueueFace(DirBetween(ctx_.pose.cell, leg.route.front()),
                 ControllerBehaviour::kFaceDirection);
  for (std::size_t k = 0; k < leg.route.size(); ++k) {
    const ControllerBehaviour b = leg.along_obstacle[k] ? ControllerBehaviour::kWallFollow
                                                        : ControllerBehaviour::kForward;
    ctx_.QueueFace(DirBetween(ctx_.planned.cell, leg.route[k]), b);
    ctx_.queue.push_back({MoveKind::kForward, b});
    ctx_.planned.cell = leg.route[k];
  }
}

}  // namespace topocover
