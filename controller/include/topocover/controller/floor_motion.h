// How a robot on a continuous floor (a Khepera) carries out the topological
// controller's moves, where its obstacles do not fall on the map grid: the floor
// between a strip and what bounds it is swept too. By concern, each in its file:
//   sensor geometry (floor_sensing.h): what the readings say lies ahead and beside;
//   lattice (floor_lattice.cc): the cells laid so that a wall beside the start runs
//     along the first strip;
//   approach (floor_approach.cc): a strip end closed in on, a face, a wall at an
//     angle or a post;
//   bypass (floor_bypass.cc): an obstacle to one side of a strip passed;
//   wall following (floor_wall_follow.cc): the obstacle beside a strip followed,
//     and the wall at an angle a strip end closed in on, to the next strip;
//   band pass (floor_band_pass.cc): the band a strip leaves by a wall driven back;
//   join (floor_join.cc): the next strip reached along a wall the strip ends step
//     back along.
// docs/topological-controller.md ("On a continuous floor") says why each is there.
#pragma once

#include "topocover/controller/strip_motion.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct FloorMotionOptions {
  // At a strip end blocked by something the forward sensors see, creep up to it
  // (to `approach_gap` of it, at most 0.9 strip steps; the robot counts as in its
  // map cell meanwhile) before turning, then on along the next strip: the floor
  // between the cell and the obstacle is swept.
  bool approach_obstacles = true;
  double approach_gap = 6.0;  // length units
  // With approach_obstacles: an obstacle ahead that is not a face both forward
  // sensors see alike (a wall at an angle, a post, a pillar; or one the map holds
  // that the sensors do not reach yet) is approached too, in steps, each to
  // `round_approach_gap` of what the readings then allow (a point anywhere in a
  // field, a straight wall at any angle the fields leave open, nothing nearer than
  // a forward sensor's reach when it sees nothing), at most 0.9 strip steps, if
  // that is more than 0.1 strip steps. The robot comes straight back to its cell's
  // centre unless the next move runs sideways (the next strip): then it backs out
  // only as far as that move needs to pass what the sensors on that side see, and
  // with follow_side_walls the move follows the wall (FollowWall, the wall on the
  // side the robot closed in on, `approach_gap` from it, up to half a strip step
  // towards it but no more than 0.9 strip steps past the row's line, away from it
  // as far as it closes in; only where the side sensor then sees the wall within 0.3
  // strip steps of that gap), so the wedge between two
  // strip ends at the wall is swept. So does the next-strip move from a face the
  // diagonal sensors see at an angle. A contour move cut short by a bump steps back
  // onto the row's line and finishes as a plain move.
  bool approach_round_obstacles = true;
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
  // back: it comes back the way it went and the strip ends there as before.
  bool bypass_obstacles = false;
  double bypass_shift = 0.5;  // strip steps, in (0, 0.5]
  int bypass_cells = 3;
  // Along a strip with an obstacle in the map cells beside it, follow it with the
  // side sensors (Robot::FollowWall): the robot moves sideways to `wall_gap` of
  // it, but stays within 0.45 strip steps of its cells' centre line, so it stays in
  // its map cells; readings taken off a cell's centre are referred to it. The
  // lattice is laid so that a wall beside the start runs `wall_gap` from the first
  // strip.
  bool follow_side_walls = true;
  double wall_gap = 8.0;  // length units
  // With follow_side_walls: a strip with an obstacle beside it along at least 60%
  // of it (the one that ends the sweep against it, or the first of a cell that
  // starts beside one), or along 45% of it from the end the robot stands at, leaves
  // a band of up to a strip step between its disc and the obstacle. When the side
  // sensor says the band is wider than 0.1 strip steps, the robot drives that
  // stretch back along the obstacle, up to 0.9 strip steps off its centre line (its
  // map cell held meanwhile, readings not folded in), then returns to the line.
  bool band_passes = true;
  // With approach_obstacles, on a robot that turns by any angle: the next-strip
  // move from a strip end closed in on a wall at an angle, where the strip end in
  // the column before, closed in on along the same heading, lies a strip step
  // across and 0.1 to 2 strip steps along from this one (a straight wall assumed
  // through the two). The robot stays at the strip end and drives straight on to
  // where that line crosses the next column's centre line, held back to `wall_gap`
  // from it, in the cell the controller enters the next strip at (where the wall
  // falls back along the sweep, rows back along the strip) or, where it rises, in
  // the last free unvisited cell on from there (the strip is then driven back from
  // it alone); no farther than 0.9 strip steps past that cell's centre. There it
  // closes in on the wall in steps as a round approach does and comes back to the
  // cell's centre, facing along the strip. The wedge between the two strip ends is
  // swept; the slide back along the strip, the step across and the close-in at the
  // next strip's start, or the drive up to the next strip's end and back, are not
  // driven. Where the line lies short of that cell's centre by more than 0.3 strip
  // steps or past it by more than 1.2, or the forward sensors see something on the
  // way, the plain moves run instead; a contact on the way brings the robot back to
  // the strip end and they run from there.
  bool join_along_walls = true;

  bool IsValid(std::string* error) const;
};

struct FloorMotionSummary {
  int approaches = 0;          // strip ends crept up to
  int wall_follows = 0;        // strip moves that followed an obstacle beside them
  int band_passes = 0;         // strips driven back along the obstacle beside them
  int bypasses = 0;            // obstacles a strip went past on one side
  int bypasses_abandoned = 0;  // ... of which it came back from
  int contacts = 0;            // band passes and bypasses cut short by a bump
  int contour_moves = 0;       // next-strip moves along the wall a strip closed in on
  int contour_contacts = 0;    // ... cut short by a bump, finished from the row's line
  // Next-strip moves from a strip end closed in on, stopped by a contact and tried
  // again from the row's centre line.
  int off_line_contacts = 0;
  int joins = 0;          // next strips reached along the wall (join_along_walls)
  int join_contacts = 0;  // ... cut short by a bump, the plain moves run instead
};

class FloorMotion final : public StripMotion {
 public:
  explicit FloorMotion(const FloorMotionOptions& options = {});

  std::string_view Name() const override { return "floor"; }
  bool IsValid(std::string* error) const override { return options_.IsValid(error); }
  const FloorMotionOptions& options() const { return options_; }
  const FloorMotionSummary& summary() const { return summary_; }

  void LayLattice(Robot& robot, MotionContext& c) override;
  void QueueStart(MotionContext& c) override;
  void QueueStripStart(MotionContext& c, int up, int down, bool after_travel) override;
  void QueueStripMove(MotionContext& c, CellIndex next, int heading) override;
  bool QueueStripEnd(MotionContext& c, CellIndex next) override;
  bool QueueStripDone(MotionContext& c) override;
  bool QueueNextStripJoin(MotionContext& c, CellIndex entry) override;
  bool QueueLeaveStrip(MotionContext& c) override;
  bool QueueAfterContact(MotionContext& c) override;
  Executed Execute(Robot& robot, const Move& move, MotionContext& c) override;

 private:
  // Lattice: lays it by a wall beside the start; whether it moved it.
  bool AnchorLattice(Robot& robot, MotionContext& c);

  // Approach.
  void CloseIn(Robot& robot, MotionContext& c, bool flank_needed);
  void RoundApproach(Robot& robot, MotionContext& c);
  // Straight on in up to four steps, each as far as the readings `now` (taken
  // where the robot stands, facing its heading; the last ones once it stops) leave
  // room for to the round approach's gap, `most` in all; where it stops at the
  // wall, a touch is recorded.
  struct Approached {
    double advanced = 0.0;
    bool bumped = false;
    bool at_wall = false;  // stopped `gap` from what the readings see
  };
  Approached ApproachInSteps(Robot& robot, MotionContext& c,
                             std::vector<RangeReading>& now, double most);
  void BackToCellCentre(Robot& robot, MotionContext& c);
  // Which way the queue's next move goes after its turns: +1 to the left of the
  // heading now, -1 to the right, 0 ahead, behind or not a move.
  static int NextMoveSide(const MotionContext& c);
  // Whether the face the forward sensors see `ahead` (the readings at the cell's
  // centre) lies square across the strip, by what the diagonal sensors see.
  static bool SquareAcross(const MotionContext& c, double ahead);

  // Bypass: the side (+1 left of the heading, -1 right) an obstacle blocking the
  // strip ahead at `next` may be passed on; 0: none.
  int BypassSide(const MotionContext& c, CellIndex next) const;
  // Passes the obstacle ahead on `side`; the strip goes on from where it ends
  // (from where it began when it came straight back).
  void Bypass(Robot& robot, MotionContext& c, int side);

  // Wall following: +1 / -1 when the map cell left / right of `next` (a strip move
  // along `heading`) is an obstacle (the sweep's side first), else 0.
  int WallSide(const MotionContext& c, CellIndex next, int heading) const;
  MotionOutcome FollowWall(Robot& robot, MotionContext& c, int side);
  // Next-strip moves along a wall: +1 / -1 when `move` leaves a strip end closed in
  // on a wall, the wall then on that side of the heading; else 0.
  int ContourSide(const Move& move, const MotionContext& c) const;
  // Carries out `move` along that wall, or as a plain move where the side sensor
  // does not see it beside the robot.
  Executed FollowContour(Robot& robot, const Move& move, MotionContext& c, int side);
  // How far the robot stands past its row's centre line, along the heading it
  // closed in on.
  static double Depth(const Robot& robot, const MotionContext& c);

  // Join along the wall: where a strip end closed in on a wall stood, remembered
  // by map column and the heading closed in along: `at`, where the body's centre
  // (odometry) stands the round approach's gap from the wall (a face closed in on
  // farther off is taken as near square across); `gap`, the gap it closed in to.
  struct WallTouch {
    Point2d at;
    double gap = 0.0;
  };
  void RecordTouch(const Robot& robot, const MotionContext& c, double gap);
  // Where a join from the strip end the robot stands at (its heading the one it
  // closed in along) to the next strip, entered at `entry` by the controller's
  // moves, ends: on that column's centre line, on the line through the last two
  // touches; nullopt where it does not apply.
  struct JoinPlan {
    CellIndex target;  // the cell it ends in
    Point2d end;
    // The touch it stands for, at the round approach's gap (not when the end was
    // held back from the wall).
    std::optional<Point2d> touch;
  };
  std::optional<JoinPlan> PlanJoin(const Robot& robot, const MotionContext& c,
                                   CellIndex entry) const;
  // At a strip end just closed in on: whether a join queued next will be driven
  // (else it is taken off the queue).
  bool JoinNext(const Robot& robot, MotionContext& c);
  void JoinAlongWall(Robot& robot, const Move& move, MotionContext& c);

  // Band pass: queues the band pass of the strip just finished when it is due.
  bool QueueBandPass(MotionContext& c);
  void BandMove(Robot& robot, MotionContext& c, int side);
  void ShiftAcross(Robot& robot, MotionContext& c, int side, double distance);
  void BackToLine(Robot& robot, MotionContext& c, int side);

  // Shared moves. Before a move along the strips: a sideways move back towards the
  // cells' centre line when the robot stands more than 0.1 strip steps beyond
  // what the move allows (`allowed_left`: + that far left of the line, - right);
  // whether it moved.
  bool SidestepTowardLine(Robot& robot, MotionContext& c, double allowed_left);
  // Turn towards `toward` (+1 left, -1 right), forward by `distance`, turn back.
  // With `keep_gap`, no nearer than that to what the forward sensors then see.
  void MoveSideways(Robot& robot, MotionContext& c, int toward, double distance,
                    std::optional<double> keep_gap = std::nullopt);
  // Turns round, drives `distance` back, turns round again.
  static void BackOut(Robot& robot, MotionContext& c, double distance);

  GridMotion grid_;  // turns and plain moves, as on the grid
  FloorMotionOptions options_;
  FloorMotionSummary summary_;
  bool anchored_ = false;  // the lattice was laid by a wall beside the start
  // The strip end the robot stands at was closed in on a wall at an angle (or a
  // post), not on a face across the strip.
  bool contour_end_ = false;
  // Where the last move stopped off the row's line was tried again from: once.
  std::optional<MapPose> retried_from_;
  std::map<std::pair<int, int>, WallTouch> touches_;  // by (column, heading)
};

}  // namespace topocover
