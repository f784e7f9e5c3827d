// The motion seam: how a robot carries out the topological controller's moves.
// The controller decides in map cells (which way to face, the next cell along the
// strip, where a strip ends, the cell the next strip starts from, the cells of a
// travel route) and queues moves; a StripMotion turns them into motion commands
// for one kind of robot. On the grid (GridMotion) a move is one cell forward and a
// turn a turn; on a continuous floor (FloorMotion) a strip end is closed in on, an
// obstacle beside a strip followed, a post passed, the band a strip leaves by a
// wall driven. The hooks below are the points of a strip where a robot may do
// more than the grid's moves; each returns what it queued.
#pragma once

#include "topocover/controller/cell_lattice.h"
#include "topocover/controller/coverage_log.h"
#include "topocover/controller/free_space_belief.h"
#include "topocover/controller/landmark_detection.h"
#include "topocover/controller/robot.h"

#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace topocover {

enum class MoveKind {
  kForward,    // to the next map cell's centre along the heading
  kTurnLeft,   // 90 degrees in place
  kTurnRight,  //
  // A continuous floor's (FloorMotion):
  kFollowWall,        // as kForward, the obstacle on `side` followed
  kCloseIn,           // up to the obstacle ahead, at a strip end
  kBackToCellCentre,  // along the heading to the centre of the cell counted in
  kBypass,            // past the obstacle ahead on `side`, along the strip
  kShiftAcross,       // sideways by `distance` towards `side` (a band pass's start)
  kBandMove,          // a cell back along the strip, the obstacle on `side` followed
  kBackToLine,        // sideways back onto the cells' centre line, away from `side`
  // To the next strip's first cell along the wall a strip end was closed in on, in
  // place of the moves queued after it up to the next-strip move (those run where
  // it cannot be driven): a wall at an angle the strip ends step back along.
  kJoinAlongWall,
};

struct Move {
  MoveKind kind = MoveKind::kForward;
  ControllerBehaviour behaviour = ControllerBehaviour::kForward;
  // +1 the left of the heading, -1 the right (see MoveKind).
  int side = 0;
  double distance = 0.0;  // kShiftAcross
  CellIndex target{};     // kJoinAlongWall: the next strip's first cell
  // kCloseIn: anything but a face across the strip is approached only where the 45
  // degree sensor on the side of the nearer forward reading sees it too, or where no
  // forward sensor sees anything (a strip entered from the side may stand beside the
  // end of a wall seen edge on, whose face the forward sensors see farther on).
  bool flank_needed = false;
};

// The strip being driven.
struct StripProgress {
  CellRun run;               // its cells covered so far
  int dir = 1;               // +1 along +u, -1 along -u, 0 nothing to drive
  bool turned = false;       // the turn around at its first end is done
  bool lateral = false;      // entered from the previous strip by a next-strip move
  bool band_passed = false;  // driven back along the obstacle beside it
  std::optional<int> bypass_tried_at;  // the row (u) a bypass came straight back at
};

// What the controller does for its motion.
class MotionHost {
 public:
  // Senses, refers the readings to the centre of the cell the robot counts as
  // standing in, and folds them into the belief.
  virtual void Sense(Robot& robot) = 0;
  // The robot stood on `cell`: the belief counts a visit, the map learns of it.
  virtual void Visit(CellIndex cell) = 0;
  // A line in the controller's log.
  virtual void Note(ControllerBehaviour behaviour, std::string note) = 0;
  virtual ControllerBehaviour CurrentBehaviour() const = 0;
  // The side (+1 +v, -1 -v) the cell being covered is swept towards.
  virtual int SweepSide() const = 0;

 protected:
  ~MotionHost() = default;
};

// The state the controller and its motion share.
struct MotionContext {
  MotionHost* host = nullptr;
  FreeSpaceBelief* belief = nullptr;
  CellLattice lattice;
  std::vector<RangeSensorSpec> sensors;  // the robot's
  double body = 0.0;                     // its body diameter
  MapPose pose;                          // where the robot counts as standing
  MapPose planned;                       // ... once the queued moves have run
  // The last readings, referred to the centre of the robot's cell.
  std::vector<RangeReading> readings;
  // The robot stands off its cell's centre: readings are not folded into the
  // belief until a move brings it back.
  bool off_centre = false;
  // The robot turns by any angle (RobotDescription::turns_any_angle).
  bool turns_any_angle = false;
  std::deque<Move> queue;
  long long commands = 0;  // motion commands issued
  StripProgress strip;

  // Queues the turns from the planned heading to map direction `dir`.
  void QueueFace(int dir, ControllerBehaviour behaviour);
};

class StripMotion {
 public:
  virtual ~StripMotion() = default;

  virtual std::string_view Name() const = 0;
  // Whether its options hold; `error` says why not.
  virtual bool IsValid(std::string* error) const {
    static_cast<void>(error);
    return true;
  }

  // Before the robot's pose is first taken: may lay the lattice elsewhere.
  virtual void LayLattice(Robot& robot, MotionContext& c) {
    static_cast<void>(robot);
    static_cast<void>(c);
  }
  // After the first sensing: the moves the start needs before the first strip.
  virtual void QueueStart(MotionContext& c) { static_cast<void>(c); }
  // A strip begun where the robot stands (after a travel: `after_travel`), with
  // `up` and `down` cells to cover along +u and -u.
  virtual void QueueStripStart(MotionContext& c, int up, int down, bool after_travel) {
    static_cast<void>(c), static_cast<void>(up), static_cast<void>(down);
    static_cast<void>(after_travel);
  }
  // One cell on along the strip to `next`, the robot facing `heading`.
  virtual void QueueStripMove(MotionContext& c, CellIndex next, int heading) {
    static_cast<void>(next), static_cast<void>(heading);
    c.queue.push_back({MoveKind::kForward, ControllerBehaviour::kForward});
  }
  // The strip cannot go on into `next`. True: the robot passes what blocks it (the
  // strip goes on after the queued moves); false: it ends here, after the queued
  // moves, if any.
  virtual bool QueueStripEnd(MotionContext& c, CellIndex next) {
    static_cast<void>(c), static_cast<void>(next);
    return false;
  }
  // The strip is done; whether moves were queued before it closes.
  virtual bool QueueStripDone(MotionContext& c) {
    static_cast<void>(c);
    return false;
  }
  // The next strip is entered at `entry`, in the next column, rows back along the
  // strip just done: the moves queued after this hook slide the robot back along the
  // strip and across. A motion may queue one move before them that reaches `entry`
  // its own way and takes them off the queue where it does; whether it queued one.
  virtual bool QueueNextStripJoin(MotionContext& c, CellIndex entry) {
    static_cast<void>(c), static_cast<void>(entry);
    return false;
  }
  // The strip had nothing to drive; whether moves were queued before the move to
  // the next strip.
  virtual bool QueueLeaveStrip(MotionContext& c) {
    static_cast<void>(c);
    return false;
  }
  // A move into the next map cell was stopped by a contact. True: the robot had
  // not set out from where the map's moves start (its cell's centre line), so what
  // it touched need not be in the cell ahead; the moves queued take it there and the
  // move is planned again. False: the cell ahead is what stopped it.
  virtual bool QueueAfterContact(MotionContext& c) {
    static_cast<void>(c);
    return false;
  }

  // What Execute did. `complete`: the motion took care of everything (pose, visits,
  // sensing). Else the controller takes `outcome` of a turn or, `cell_move`, a
  // move into the next map cell: it counts the command, takes the pose, records
  // the visit (or the bump) and senses.
  struct Executed {
    bool complete = false;
    bool cell_move = false;
    MotionOutcome outcome;
    std::string failure;  // non-empty: the run cannot go on

    static Executed Turn(MotionOutcome outcome) { return {false, false, outcome, {}}; }
    static Executed CellMove(MotionOutcome outcome) { return {false, true, outcome, {}}; }
    static Executed Complete() { return {true, false, {}, {}}; }
    static Executed Failure(std::string why) { return {true, false, {}, std::move(why)}; }
  };
  // Carries out `move`, already taken off the queue.
  virtual Executed Execute(Robot& robot, const Move& move, MotionContext& c) = 0;
};

// The grid's: moves of one cell, turns of 90 degrees, nothing else.
class GridMotion final : public StripMotion {
 public:
  std::string_view Name() const override { return "grid"; }
  Executed Execute(Robot& robot, const Move& move, MotionContext& c) override;
};

}  // namespace topocover
