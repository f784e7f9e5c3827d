// The topological coverage controller of the source thesis (Wong 2006, chapters 4
// and 6.4): online coverage of an unknown environment by slice decomposition, with
// landmarks at the topology changes of the sweep, a topological map, and a state
// machine of three states, each a state machine of behaviours:
//   boundary (the start state): forward, wall follow, turn around;
//   normal: forward, next strip;
//   travel: face direction, choose, wall follow, forward.
// It sees the world only through Robot (range readings, odometry, motion) and works
// in the robot's length unit. docs/topological-controller.md says how each part is
// read and built.
#pragma once

#include "topocover/controller/free_space_belief.h"
#include "topocover/controller/landmark_detection.h"
#include "topocover/controller/planner.h"
#include "topocover/controller/topological_map.h"

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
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
  // At a strip end blocked by something the forward sensors see, creep up to it
  // (to `approach_gap` of it, at most 0.45 strip steps, so the robot stays in its
  // map cell) before turning, then on along the next strip: the floor between the
  // cell and the obstacle is swept. For a robot whose obstacles do not fall on the
  // map grid (a Khepera); on the grid there is nothing to gain.
  bool approach_obstacles = false;
  double approach_gap = 6.0;  // length units
  // With approach_obstacles: an obstacle ahead that is not a face both forward
  // sensors see alike (a post, a pillar) is approached too, to
  // `round_approach_gap` of the nearest point any front-half sensor's field may
  // hold, if that is more than 0.1 strip steps, and the robot comes straight back
  // to its cell's centre (the move after may run along the obstacle).
  bool approach_round_obstacles = false;
  double round_approach_gap = 3.0;  // length units
  // With approach_obstacles: a strip blocked by an obstacle that lies to one side
  // of its line (a post, a pillar, the corner of a box: the forward and 45 degree
  // sensors on one side see it, those on the other side see nothing or see it
  // much farther, nothing is beside the robot on its side, and the side sensors
  // leave room for the step across) is passed on the other side rather than ended
  // there: the robot steps `bypass_shift` strip steps sideways, goes on along the
  // strip cell by cell while its forward sensors see nothing, keeping at least
  // `wall_gap` from the obstacle, and steps back onto the line at the first cell
  // where the sensors on the obstacle's side see nothing beside and nothing lies in
  // the way across, at most `bypass_cells` cells on; the cells passed count as
  // covered by the strip. Only within one cell of the decomposition (the column
  // the sweep came from not uncovered beside where the pass ends). No way on or
  // back: it comes back the way it went and the strip ends there as before. For a
  // robot whose obstacles do not fall on the map grid (a Khepera): the floor
  // beside the obstacle is swept by this strip.
  bool bypass_obstacles = false;
  double bypass_shift = 0.5;  // strip steps, in (0, 0.5]
  int bypass_cells = 3;
  // Along a strip with an obstacle in the map cells beside it, follow it with the
  // robot's side sensors (Robot::FollowWall): the robot moves sideways to
  // `wall_gap` of it, but stays within 0.45 strip steps of its cells' centre line,
  // so it stays in its map cells; readings taken off a cell's centre are referred
  // to it. The floor between the strip and the obstacle is swept. For a robot whose
  // obstacles do not fall on the map grid (a Khepera).
  bool follow_side_walls = false;
  double wall_gap = 8.0;  // length units
  // With follow_side_walls: a strip with an obstacle beside it along at least 60%
  // of it (the one that ends the sweep against it, or the first of a cell that
  // starts beside one) leaves a band of up to a strip step between its disc and the
  // obstacle. When the side sensor says the band is wider than 0.1 strip steps, the
  // robot drives the strip back along the obstacle, up to 0.9 strip steps off its
  // centre line (its map cell held meanwhile, readings not folded in), then returns
  // to the line.
  bool band_passes = true;

  bool IsValid(std::string* error) const;
};

enum class ControllerState { kBoundary, kNormal, kTravel, kDone };
enum class ControllerBehaviour {
  kForward,
  kNextStrip,
  kWallFollow,
  kTurnAround,
  kFaceDirection,
  kChoose,
  kNone,
};
std::string_view ToString(ControllerState state);
std::string_view ToString(ControllerBehaviour behaviour);

struct ControllerLogEntry {
  long long step = 0;  // motion commands issued before this change
  ControllerState state = ControllerState::kBoundary;
  ControllerBehaviour behaviour = ControllerBehaviour::kNone;
  std::string note;  // why (a landmark, a goal, ...); may be empty
};

// One change of the topological map, in order, so a viewer can replay its growth.
// Nodes are named by tag; nodes are never removed, edges may be.
struct MapEvent {
  enum class Op { kAddNode, kSetKind, kAddEdge, kRemoveEdge };
  long long step = 0;  // motion commands issued before the change
  Op op = Op::kAddNode;
  int tag = 0;        // the node (add node, set kind) or an edge's first end
  int other_tag = 0;  // an edge's second end
  NodeKind node_kind = NodeKind::kObstacle;  // add node, set kind: the new kind
  EdgeKind edge_kind = EdgeKind::kOpen;      // add or remove edge
};
std::string_view ToString(MapEvent::Op op);

struct TopologicalCoverageSummary {
  int cells = 0;                // decomposition cells opened
  int splits = 0, merges = 0;   // landmark events detected
  int travels = 0;              // travel-state episodes
  int frontier_recoveries = 0;  // uncovered cells found by the final sweep of the belief
  int probes = 0;               // trips to look closer at cells that may be safe
  int shortcuts = 0;            // travels that left the map path for a direct route
  int contacts = 0;             // forward moves the robot stopped short (a bump)
  int approaches = 0;           // strip ends crept up to
  int wall_follows = 0;         // strip moves that followed an obstacle beside them
  int band_passes = 0;          // strips driven back along the obstacle beside them
  int bypasses = 0;             // obstacles a strip went past on one side
  int bypasses_abandoned = 0;   // ... of which it came back from
};

class TopologicalCoverage final : public CoveragePlanner {
 public:
  explicit TopologicalCoverage(const TopologicalCoverageOptions& options = {});
  ~TopologicalCoverage() override;

  std::string_view Name() const override { return "topological"; }
  PlannerStatus Step(Robot& robot) override;
  std::string_view State() const override { return ToString(state_); }
  std::string_view Behaviour() const override { return ToString(behaviour_); }
  std::string FailureReason() const override { return failure_; }

  const TopologicalMap& map() const { return map_; }
  // Null before the first Step.
  const FreeSpaceBelief* belief() const { return belief_.get(); }
  const std::vector<ControllerLogEntry>& log() const { return log_; }
  const std::vector<MapEvent>& map_events() const { return map_events_; }
  const TopologicalCoverageSummary& summary() const { return summary_; }

 private:
  enum class Act {
    kForward,
    kLeft,
    kRight,
    kApproach,
    kFollowWall,
    kBandMove,
    kShiftAcross,
    kReturnToLine,
    kBypass,
    kCentre
  };
  struct Action {
    Act act;
    ControllerBehaviour behaviour;
    // kFollowWall: +1 the obstacle is on the left, -1 on the right; kBypass: the
    // side the robot passes on.
    int side = 0;
    double distance = 0.0;  // kShiftAcross: how far towards `side`
  };
  struct CellRecord {
    int id = 0;
    int sweep = -1;
    NodeId first_lo = 0, first_hi = 0;
  };
  struct Strip {
    CellRun run;               // cells of this strip covered so far
    int dir = 1;               // +1 along +u, -1 along -u
    bool turned = false;       // the turn around at the first end is done
    bool lateral = false;      // entered from the previous strip by a next-strip move
    bool band_passed = false;  // driven back along the obstacle beside it
    std::optional<int> bypass_tried_at;  // the row (u) a bypass came straight back at
  };

  void Start(Robot& robot);
  void RoundApproach(Robot& robot);
  // Which side (+1 left of the heading, -1 right) an obstacle blocking the strip
  // ahead at `next` may be passed on (see bypass_obstacles); 0: none.
  int BypassSide(CellIndex next) const;
  // Passes the obstacle ahead on `side`; the strip goes on from where it ends
  // (from where it began when it came straight back).
  void Bypass(Robot& robot, int side);
  // How far the body can go straight on before it may touch what the front half's
  // sensors see in `readings` (each reading a point somewhere in its field: the
  // worst case); nullopt when nothing lies in the way. `ahead_seen`: whether a
  // forward sensor saw something.
  std::optional<double> RoomAhead(const std::vector<RangeReading>& readings,
                                  bool* ahead_seen) const;
  // Before a move along the strips: a sideways move back towards the cells'
  // centre line when the robot stands more than 0.1 strip steps beyond what the
  // move allows (`allowed_left`: + that far left of the line, - right); whether
  // it moved.
  bool SidestepTowardLine(Robot& robot, double allowed_left);
  // Turn towards `toward` (+1 left, -1 right), forward by `distance`, turn back.
  // With `keep_gap`, no nearer than that to what the forward sensors then see (a
  // side sensor's reading at the end of its range is coarse).
  void MoveSideways(Robot& robot, int toward, double distance,
                    std::optional<double> keep_gap = std::nullopt);
  // A move to the next cell centre `along` away, clamped to what a move may be.
  double MoveLength(double along) const;
  // How far the body may go towards something read `reading` from its centre and
  // stop `gap` short of it (negative: it is nearer than that already).
  double RoomBefore(double reading, double gap) const {
    return reading - 0.5 * body_ - gap;
  }
  // Which way the queue's next move goes after its turns: +1 to the left of the
  // heading now, -1 to the right, 0 ahead, behind or not a move.
  int NextMoveSide() const;
  // Lays the lattice by a wall beside the start; whether it moved it.
  bool AnchorLattice(Robot& robot);
  // The nearest of the last readings of the sensors facing `side` (+1 left, -1
  // right of the heading), referred to the cell centre; nullopt when they saw nothing.
  std::optional<double> NearestBeside(int side) const;
  // Where odometry puts the robot: `along`, how far the next map cell's centre is
  // along the heading; `across`, how far it stands off its cell's centre line
  // towards `side` (+1 left, -1 right).
  struct Offsets {
    double along = 0.0, across = 0.0;
  };
  Offsets OffsetsFrom(const Robot& robot, int side) const;
  PlannerStatus Execute(Robot& robot, const Action& action);
  void Sense(Robot& robot);
  MapPose PoseFromOdometry(const Robot& robot) const;
  void Decide();
  void SetState(ControllerState state, ControllerBehaviour behaviour,
                std::string note = {});
  void SetBehaviour(ControllerBehaviour behaviour);

  // Strips.
  void EnterStrip();
  void ContinueStrip();
  void OnStripComplete();
  // Queues the band pass of the strip just finished when it is due (see
  // band_passes); false when not.
  bool QueueBandPass();
  void QueueFace(int dir, ControllerBehaviour behaviour);
  // The centre of a map cell in the start frame (the lattice may be shifted, see
  // follow_side_walls).
  Point2d CentreOf(CellIndex c) const {
    return {origin_.x + c.i * dx_, origin_.y + c.j * dx_};
  }
  // +1 / -1 when the map cell left / right of `next` (a strip move in `dir`) is an
  // obstacle (the sweep's side first), else 0.
  int WallSide(CellIndex next, int dir) const;
  void QueueMoves(const std::vector<CellIndex>& cells, ControllerBehaviour behaviour);

  // Map building.
  NodeId NodeAtOrNew(CellIndex cell, NodeKind kind);
  void Connect(NodeId a, NodeId b, EdgeKind kind);
  void RegisterUncovered(const CellRun& run, const CellRun& strip);
  void OpenCell(const CellRun& first_strip);
  void CloseCell();
  void SetKind(NodeId node, NodeKind kind);
  void OnVisit(CellIndex cell);
  int ChooseSweep(const CellRun& strip) const;

  // Travel.
  void BeginTravel();
  bool PlanTravel();
  std::optional<CellIndex> NextFrontierOrViewpoint(bool* probe);
  void ContinueTravel();

  TopologicalCoverageOptions options_;
  double dx_ = 1.0;
  bool started_ = false;
  std::unique_ptr<FreeSpaceBelief> belief_;
  TopologicalMap map_;
  std::unordered_map<std::uint64_t, NodeId> node_at_;
  MapPose pose_;
  MapPose planned_;  // the pose once the queued actions have run
  std::vector<RangeReading> readings_;
  // The robot stands off its cell's centre after an approach: readings are not
  // folded into the belief until the next forward move brings it back.
  bool off_centre_ = false;
  std::deque<Action> queue_;
  ControllerState state_ = ControllerState::kBoundary;
  ControllerBehaviour behaviour_ = ControllerBehaviour::kNone;
  long long commands_ = 0;
  std::string failure_;
  std::vector<ControllerLogEntry> log_;
  std::vector<MapEvent> map_events_;
  TopologicalCoverageSummary summary_;

  int default_sweep_ = -1;
  std::optional<CellRecord> cell_;
  Point2d origin_;  // the lattice point of map cell (0, 0), start frame
  // During a band pass: the map column (v) the robot counts as standing in, whatever
  // its sideways offset.
  std::optional<int> hold_column_;
  // After closing in on a wall at a strip end (up to 0.9 strip steps past the cell
  // centre): the map row (u) the robot counts as standing in, until its next move
  // along the strips.
  std::optional<int> hold_row_;
  int hold_dir_ = 0;  // the heading the robot closed in along (hold_row_)
  std::vector<RangeSensorSpec> sensors_;  // the robot's, from Start
  double body_ = 0.0;                     // its body diameter
  Strip strip_;
  bool pending_enter_ = false;  // the next decision starts a strip where the robot is
  bool enter_lateral_ = false;  // ... which it reached by a next-strip move
  bool enter_after_travel_ = false;  // ... or at the end of a travel
  long live_uncovered_ = 0;          // nodes of kind uncovered on the map
  NodeId last_node_ = 0;
  // Travel: the node path and the index of the node being driven to.
  std::vector<NodeId> travel_path_;
  std::size_t travel_index_ = 0;
  int replans_ = 0;
  bool travel_probe_ = false;  // the goal is a viewpoint, not an uncovered cell
  CellIndex best_target_;
  std::unordered_set<std::uint64_t> tried_viewpoints_;
};

}  // namespace topocover
