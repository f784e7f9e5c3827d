// The topological coverage controller of the source thesis (Wong 2006, chapters 4
// and 6.4): online coverage of an unknown environment by slice decomposition, with
// landmarks at the topology changes of the sweep, a topological map, and a state
// machine of three states, each a state machine of behaviours:
//   boundary (the start state): forward, wall follow, turn around;
//   normal: forward, next strip;
//   travel: face direction, choose, wall follow, forward.
// It decides in map cells and sees the world only through Robot (range readings,
// odometry, motion), in the robot's length unit; how the robot carries out its moves
// is a StripMotion's (strip_motion.h: the grid's, or a continuous floor's in
// floor_motion.h). docs/topological-controller.md says how each part is read and
// built.
#pragma once

#include "topocover/controller/coverage_log.h"
#include "topocover/controller/free_space_belief.h"
#include "topocover/controller/path_parts.h"
#include "topocover/controller/planner.h"
#include "topocover/controller/strip_motion.h"
#include "topocover/controller/topological_map.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct TopologicalCoverageOptions {
  // The zigzag's inter-strip distance dx, in robot length units; 0 = the robot's
  // body diameter (one cell on the grid: strips touch, the clearance rule keeps the
  // robot off obstacles).
  double strip_step = 0.0;
  // Map cells of clearance kept from every obstacle.
  int clearance_cells = 1;
  // Tolerance matching a range reading to a cell distance, in length units;
  // 0 = 1e-6 strip steps (exact sensors).
  double range_tolerance = 0.0;
  // An obstacle cell seen free by this many more readings than named it becomes free
  // again (FreeSpaceBeliefOptions::free_views_to_clear); 0 = never (exact sensors).
  int free_views_to_clear = 0;
  // Sweep towards the right of the start heading (true) or its left.
  bool sweep_right = true;
  // In travel, leave the map path for a direct route over known free space to the
  // goal when that route is no longer than the rest of the path.
  bool shortcut_travel = true;
  // A forward move the robot stops short (a bump: contact, or a proximity stop on a
  // real robot) fails the run (false), or marks the cell ahead blocked and goes on
  // (true). On the grid a bump means the belief was wrong, so it fails there.
  bool continue_after_bump = false;

  bool IsValid(std::string* error) const;
};

struct TopologicalCoverageSummary {
  int cells = 0;                // decomposition cells opened
  int splits = 0, merges = 0;   // landmark events detected
  int travels = 0;              // travel-state episodes
  int frontier_recoveries = 0;  // uncovered cells found by the final sweep of the belief
  int probes = 0;               // trips to look closer at cells that may be safe
  int shortcuts = 0;            // travels that left the map path for a direct route
  int contacts = 0;             // moves into the next cell the robot stopped short
  PathBreakdown path;           // the motion commands' lengths by part (path_parts.h)
};

class CoverageMap;
class Travel;
struct CellRecord;

class TopologicalCoverage final : public CoveragePlanner, private MotionHost {
 public:
  // `motion` null: the grid's (GridMotion).
  explicit TopologicalCoverage(const TopologicalCoverageOptions& options = {},
                               std::unique_ptr<StripMotion> motion = nullptr);
  ~TopologicalCoverage() override;

  std::string_view Name() const override { return "topological"; }
  // Carries out one queued move (deciding the next ones first when none is
  // queued): on the grid one motion command; a continuous floor's moves may be
  // several (a sideways step is a turn, a move and a turn; a bypass, a few cells).
  PlannerStatus Step(Robot& robot) override;
  std::string_view State() const override { return ToString(state_); }
  std::string_view Behaviour() const override { return ToString(behaviour_); }
  std::string FailureReason() const override { return failure_; }

  const TopologicalMap& map() const;
  // Null before the first Step.
  const FreeSpaceBelief* belief() const { return belief_.get(); }
  const std::vector<ControllerLogEntry>& log() const { return log_; }
  const std::vector<MapEvent>& map_events() const;
  const TopologicalCoverageSummary& summary() const { return summary_; }
  const StripMotion& motion() const { return *motion_; }

 private:
  // MotionHost.
  void Sense(Robot& robot) override;
  void Visit(CellIndex cell) override;
  void Note(ControllerBehaviour behaviour, std::string note) override;
  ControllerBehaviour CurrentBehaviour() const override { return behaviour_; }
  int SweepSide() const override;

  void Start(Robot& robot);
  // After a move into the next cell or a turn: the pose, the visit or the bump, and
  // the readings.
  PlannerStatus AfterMove(Robot& robot, const StripMotion::Executed& done);
  void Decide();
  void SetState(ControllerState state, ControllerBehaviour behaviour,
                std::string note = {});
  void SetBehaviour(ControllerBehaviour behaviour);

  // Strips.
  void EnterStrip();
  void ContinueStrip();
  void OnStripComplete();
  int ChooseSweep(const CellRun& strip) const;
  // Travel.
  void BeginTravel();
  void ContinueTravel();

  TopologicalCoverageOptions options_;
  std::unique_ptr<StripMotion> motion_;
  bool started_ = false;
  std::unique_ptr<FreeSpaceBelief> belief_;
  MotionContext ctx_;
  std::unique_ptr<CoverageMap> map_;
  std::unique_ptr<Travel> travel_;
  ControllerState state_ = ControllerState::kBoundary;
  ControllerBehaviour behaviour_ = ControllerBehaviour::kNone;
  std::string failure_;
  std::vector<ControllerLogEntry> log_;
  TopologicalCoverageSummary summary_;

  int default_sweep_ = -1;
  std::unique_ptr<CellRecord> cell_;  // the decomposition cell being covered
  // How the next decision starts a strip where the robot is.
  enum class StripEntry { kNone, kInPlace, kByNextStripMove, kAfterTravel };
  StripEntry entry_ = StripEntry::kNone;
  // Travel found nothing left: plans again, or looks at a neighbour first
  // (LookAtClearableNeighbour), or ends.
  void PlanOrFinish();
  // Turns to face a neighbour held blocked on readings that may still clear it, once
  // a direction from each cell; whether it queued the turn.
  bool LookAtClearableNeighbour();
  std::optional<CellIndex> looked_from_;
  int looked_dirs_ = 0;  // bit d: direction d looked at from looked_from_
  bool plan_after_look_ = false;
};

}  // namespace topocover
