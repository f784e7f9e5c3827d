// FloorMotion's refinements, each on a scripted robot: the readings it returns are
// written here by hand, its odometry integrates the commands it is given exactly,
// and it records them. The belief is set by hand too. Lengths in mm; the robot is
// a Khepera (55 mm across) on 55 mm map cells.
#include "topocover/controller/floor_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>
#include <string>

namespace topocover {
namespace {

constexpr double kBody = 55.0, kDx = 55.0;

// What each of the eight sensors sees (mm from the robot's centre); unset: nothing.
struct Seen {
  std::optional<double> left = {}, diag_left = {}, ahead_left = {}, ahead_right = {},
                        diag_right = {}, right = {};
};

RobotDescription Khepera() {
  RobotDescription d;
  d.length_unit = "mm";
  d.body_diameter = kBody;
  const double deg = std::numbers::pi / 180.0;
  // Side, 45 degree and forward sensors on each side, then two at the back.
  for (auto [bearing, offset] : {std::pair{90.0, 20.0},
                                 {45.0, 18.0},
                                 {10.0, 8.0},
                                 {-10.0, -8.0},
                                 {-45.0, -18.0},
                                 {-90.0, -20.0},
                                 {170.0, 5.0},
                                 {-170.0, -5.0}}) {
    d.sensors.push_back({bearing * deg, 15.0 * deg, 80.0, offset});
  }
  return d;
}

std::vector<RangeReading> Readings(const Seen& s) {
  return {{s.left},
          {s.diag_left},
          {s.ahead_left},
          {s.ahead_right},
          {s.diag_right},
          {s.right},
          {},
          {}};
}

class ScriptedRobot final : public Robot {
 public:
  // What Sense returns, in order; the last one again once the script is spent.
  std::deque<Seen> script;
  // A move along the heading goes at most this far, then bumps (with `stop_once`,
  // only the next move).
  std::optional<double> stop_after;
  bool stop_once = false;
  Pose2d pose;
  std::vector<std::string> commands;

  const RobotDescription& Description() const override { return description_; }
  void Sense(std::vector<RangeReading>* readings) override {
    *readings = Readings(script.empty() ? Seen{} : script.front());
    if (script.size() > 1) script.pop_front();
  }
  Pose2d Odometry() const override { return pose; }
  MotionOutcome Forward(double distance) override {
    commands.push_back("forward " + Mm(distance));
    return Go(distance, 0.0);
  }
  MotionOutcome FollowWall(double distance, int side, double gap,
                           double max_shift) override {
    commands.push_back("follow wall " + Mm(distance) + (side > 0 ? " left" : " right") +
                       " gap " + Mm(gap) + " shift " + Mm(max_shift));
    return Go(distance, side * max_shift);
  }
  MotionOutcome CloseIn(double distance, double gap) override {
    commands.push_back("close in " + Mm(distance) + " gap " + Mm(gap));
    return Go(distance, 0.0);
  }
  MotionOutcome TurnLeft() override { return Turn(+1, "left"); }
  MotionOutcome TurnRight() override { return Turn(-1, "right"); }
  bool LastMoveBumped() const override { return bumped_; }

 private:
  static std::string Mm(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
  }
  MotionOutcome Go(double distance, double left) {
    const double d = stop_after ? std::min(distance, *stop_after) : distance;
    if (stop_once) stop_after.reset();
    bumped_ = d < distance;
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    pose.x += d * c - left * s;
    pose.y += d * s + left * c;
    return {d, bumped_};
  }
  MotionOutcome Turn(int sign, const char* name) {
    commands.push_back(name);
    pose.theta += sign * std::numbers::pi / 2;
    bumped_ = false;
    return {std::numbers::pi / 2, false};
  }
  RobotDescription description_ = Khepera();
  bool bumped_ = false;
};

// The controller's side of the seam, kept to what the tests look at.
class Host final : public MotionHost {
 public:
  MotionContext* c = nullptr;
  std::vector<CellIndex> visited;
  std::vector<std::string> notes;

  void Sense(Robot& robot) override { robot.Sense(&c->readings); }
  void Visit(CellIndex cell) override {
    visited.push_back(cell);
    c->belief->AddVisit(cell);
  }
  void Note(ControllerBehaviour, std::string note) override {
    notes.push_back(std::move(note));
  }
  ControllerBehaviour CurrentBehaviour() const override {
    return ControllerBehaviour::kForward;
  }
  int SweepSide() const override { return -1; }  // strips advance to the right
};

// A robot at the centre of map cell (0, 0) facing +u along a strip that runs +u,
// having taken the first readings of its script.
class FloorMotionTest : public ::testing::Test {
 protected:
  FloorMotionTest() : belief_(Khepera(), BeliefOptions()) {
    host_.c = &c_;
    c_.host = &host_;
    c_.belief = &belief_;
    c_.lattice = CellLattice(kDx);
    c_.sensors = Khepera().sensors;
    c_.body = kBody;
    c_.strip.run = {0, 0, 0};
    c_.strip.dir = 1;
    c_.strip.turned = true;
  }
  static FreeSpaceBeliefOptions BeliefOptions() {
    FreeSpaceBeliefOptions o;
    o.cell_size = kDx;
    return o;
  }
  // The robot's script, and its first readings taken.
  void Script(std::initializer_list<Seen> seen) {
    robot_.script = seen;
    robot_.Sense(&c_.readings);
  }
  // Runs the queue's first `n` moves as the controller would.
  void RunMoves(FloorMotion& motion, int n) {
    for (int k = 0; k < n; ++k) {
      const Move m = c_.queue.front();
      c_.queue.pop_front();
      motion.Execute(robot_, m, c_);
      c_.pose = c_.lattice.PoseOf(robot_.Odometry());
    }
  }
  // Runs the queue as the controller would, each move once.
  void RunQueue(FloorMotion& motion) {
    while (!c_.queue.empty()) {
      const Move m = c_.queue.front();
      c_.queue.pop_front();
      const StripMotion::Executed done = motion.Execute(robot_, m, c_);
      ASSERT_TRUE(done.failure.empty()) << done.failure;
      if (!done.complete) c_.pose = c_.lattice.PoseOf(robot_.Odometry());
    }
  }
  // A strip end at the face `ahead` sees, and the next strip to the right queued
  // after it (a right turn and the move).
  void EndStripThenNextToTheRight(FloorMotion& motion, std::initializer_list<Seen> seen) {
    Script(seen);
    motion.QueueStripEnd(c_, {1, 0});
    c_.queue.push_back({MoveKind::kTurnRight, ControllerBehaviour::kNextStrip});
    c_.queue.push_back({MoveKind::kForward, ControllerBehaviour::kNextStrip});
  }
  std::vector<MoveKind> Queued() const {
    std::vector<MoveKind> k;
    for (const Move& m : c_.queue) k.push_back(m.kind);
    return k;
  }

  FreeSpaceBelief belief_;
  MotionContext c_;
  Host host_;
  ScriptedRobot robot_;
};

using Commands = std::vector<std::string>;

TEST_F(FloorMotionTest, AFaceAcrossTheStripEndIsClosedInOnToTheApproachGap) {
  Script({{.ahead_left = 60.0, .ahead_right = 61.0}});
  FloorMotion motion;
  EXPECT_FALSE(motion.QueueStripEnd(c_, {1, 0}));  // the strip ends here
  EXPECT_EQ(Queued(), std::vector<MoveKind>{MoveKind::kCloseIn});
  RunQueue(motion);
  // 60 mm to the face, less the body's radius and the 6 mm gap.
  EXPECT_EQ(robot_.commands, (Commands{"close in 26.5 gap 6.0"}));
  EXPECT_EQ(motion.summary().approaches, 1);
  // It still counts as standing in its cell, off its centre.
  EXPECT_EQ(c_.lattice.fixed_row, 0);
  EXPECT_TRUE(c_.off_centre);
  EXPECT_EQ(c_.lattice.PoseOf(robot_.Odometry()).cell, (CellIndex{0, 0}));
}

TEST_F(FloorMotionTest, APostAheadIsApproachedToTheRoundGapAndLeftStraightBack) {
  // Only the left forward sensor sees it: not a face. After the step it is 30.5 mm
  // ahead: no room for another.
  Script({{.ahead_left = 50.0}, {.ahead_left = 30.5}});
  FloorMotion motion;
  motion.QueueStripEnd(c_, {1, 0});
  RunQueue(motion);
  // The nearest point its field may hold is 50 mm straight ahead: the body touches
  // it after 22.5 mm and stops the 3 mm round gap short.
  ASSERT_EQ(robot_.commands.size(), 6u);
  EXPECT_EQ(robot_.commands[0], "forward 19.5");
  EXPECT_EQ(robot_.commands[1], "left");
  EXPECT_EQ(robot_.commands[3], "forward 19.5");  // back out to the cell's centre
  EXPECT_EQ(motion.summary().approaches, 1);
  EXPECT_NEAR(robot_.pose.x, 0.0, 1e-9);
  EXPECT_NEAR(robot_.pose.y, 0.0, 1e-9);
  EXPECT_FALSE(c_.lattice.fixed_row);
}

TEST_F(FloorMotionTest, ABoxCornerIsApproachedAndTheRobotStaysWhenTheNextStripIsClear) {
  // The corner: seen by both forward sensors, 20 mm apart (more than 0.15 strip
  // steps: not a face); after the step, 19.5 mm nearer. The next strip lies to the
  // right, where the corner stands 30 mm ahead: the body passes it.
  Script({{.ahead_left = 70.0, .ahead_right = 50.0},
          {.ahead_left = 50.5, .ahead_right = 30.5}});
  FloorMotion motion;
  motion.QueueStripEnd(c_, {1, 0});
  c_.queue.push_back({MoveKind::kTurnRight, ControllerBehaviour::kNextStrip});
  c_.queue.push_back({MoveKind::kForward, ControllerBehaviour::kNextStrip});
  const Move close_in = c_.queue.front();
  c_.queue.pop_front();
  motion.Execute(robot_, close_in, c_);
  EXPECT_EQ(robot_.commands, (Commands{"forward 19.5"}));
  EXPECT_EQ(c_.lattice.fixed_row, 0);
  EXPECT_TRUE(c_.off_centre);
}

// A robot before one straight wall, for the approach at any angle. Its readings
// are worked out from the wall, not from the controller's estimate: each sensor
// sees the nearest point of the line in its field (from the robot's centre), and
// nothing beyond its range. A move stops where the body touches the wall.
class WallRobot final : public Robot {
 public:
  // The wall: the points q with q . normal = offset; the robot on the side where
  // q . normal < offset, its distance from the wall offset - q . normal.
  WallRobot(double normal_rad, double offset) : normal_(normal_rad), offset_(offset) {}
  Pose2d pose;
  std::vector<std::string> commands;
  bool touched = false;
  double least_gap = 1e9;  // the least gap between body and wall over every move

  double Gap() const {
    return offset_ - pose.x * std::cos(normal_) - pose.y * std::sin(normal_) -
           0.5 * kBody;
  }
  const RobotDescription& Description() const override { return description_; }
  void Sense(std::vector<RangeReading>* readings) override {
    readings->clear();
    const double d = Gap() + 0.5 * kBody;
    for (const RangeSensorSpec& s : description_.sensors) {
      const double off =
          std::abs(std::remainder(normal_ - pose.theta - s.bearing_rad, 2 * kPi));
      const double a = std::max(0.0, off - s.half_width_rad);  // nearest in the field
      std::optional<double> r;
      if (a < kPi / 2 && d / std::cos(a) <= s.max_range) r = d / std::cos(a);
      readings->push_back({r});
    }
  }
  Pose2d Odometry() const override { return pose; }
  MotionOutcome Forward(double distance) override {
    commands.push_back("forward");
    return Move(distance);
  }
  MotionOutcome FollowWall(double distance, int side, double gap,
                           double max_shift) override {
    char b[96];
    std::snprintf(b, sizeof b, "follow wall %s gap %.1f shift %.1f",
                  side > 0 ? "left" : "right", gap, max_shift);
    commands.push_back(b);
    return Move(distance);
  }
  MotionOutcome TurnLeft() override { return Turn(+1); }
  MotionOutcome TurnRight() override { return Turn(-1); }
  bool LastMoveBumped() const override { return touched; }

 private:
  MotionOutcome Move(double distance) {
    // How fast the gap closes per mm along the heading.
    const double closing = std::cos(pose.theta - normal_);
    double go = distance;
    if (closing > 0 && Gap() - go * closing < 0) {
      go = Gap() / closing;
      touched = true;
    }
    pose.x += go * std::cos(pose.theta);
    pose.y += go * std::sin(pose.theta);
    least_gap = std::min(least_gap, Gap());
    return {go, go < distance};
  }
  MotionOutcome Turn(int sign) {
    commands.push_back(sign > 0 ? "left" : "right");
    pose.theta += sign * kPi / 2;
    return {kPi / 2, false};
  }
  static constexpr double kPi = std::numbers::pi;
  RobotDescription description_ = Khepera();
  double normal_, offset_;
};

TEST_F(FloorMotionTest, AWallAtAnAngleAheadIsClosedInOnToAboutTheGapWithoutTouchingIt) {
  // The wall 90 mm ahead along the strip, its normal 35 to 60 degrees off the
  // heading: the next cell is blocked, the floor before the wall is not.
  belief_.SetState({1, 0}, CellState::kObstacle);
  for (double deg : {35.0, 50.0, 60.0}) {
    const double psi = deg * std::numbers::pi / 180.0;
    WallRobot wall(psi, 90.0 * std::cos(psi));
    c_.queue.clear();
    c_.pose = c_.planned = {{0, 0}, 0};
    c_.lattice.fixed_row.reset();
    wall.Sense(&c_.readings);
    FloorMotion motion;
    EXPECT_FALSE(motion.QueueStripEnd(c_, {1, 0})) << deg;
    while (!c_.queue.empty()) {
      const Move m = c_.queue.front();
      c_.queue.pop_front();
      motion.Execute(wall, m, c_);
    }
    // From 90 cos(psi) - 27.5 mm (45 to 46 mm) to within a few mm of the 3 mm
    // round gap, then back to the cell's centre (no next strip queued).
    EXPECT_FALSE(wall.touched) << deg;
    EXPECT_GE(wall.least_gap, 1.0) << deg;
    EXPECT_LE(wall.least_gap, 3.0 + 3.0) << deg;
    EXPECT_NEAR(wall.pose.x, 0.0, 1e-9) << deg;
    EXPECT_EQ(motion.summary().approaches, 1) << deg;
  }
}

TEST_F(FloorMotionTest, FromAWallAtAnAngleTheNextStripIsReachedAlongTheWall) {
  // The wall 70 mm ahead, its normal 35 degrees to the left of the heading: it
  // falls back towards the next strip, on the right. The robot stays closed in, and
  // the next-strip move follows the wall, now on its left, to the approach gap,
  // allowed towards it up to 0.9 strip steps past the row's line.
  belief_.SetState({1, 0}, CellState::kObstacle);
  const double psi = 35.0 * std::numbers::pi / 180.0;
  WallRobot wall(psi, 70.0 * std::cos(psi));
  wall.Sense(&c_.readings);
  FloorMotion motion;
  motion.QueueStripEnd(c_, {1, 0});
  c_.queue.push_back({MoveKind::kTurnRight, ControllerBehaviour::kNextStrip});
  c_.queue.push_back({MoveKind::kForward, ControllerBehaviour::kNextStrip});
  while (!c_.queue.empty()) {
    const Move m = c_.queue.front();
    c_.queue.pop_front();
    motion.Execute(wall, m, c_);
    c_.pose = c_.lattice.PoseOf(wall.Odometry());
  }
  ASSERT_GE(wall.commands.size(), 2u);
  const std::string follow = "follow wall left gap 6.0 shift ";
  ASSERT_EQ(wall.commands.back().substr(0, follow.size()), follow);
  const double shift = std::stod(wall.commands.back().substr(follow.size()));
  EXPECT_GT(shift, 5.0);
  EXPECT_LE(shift, 27.5);
  EXPECT_EQ(wall.commands[wall.commands.size() - 2], "right");
  EXPECT_EQ(motion.summary().contour_moves, 1);
  EXPECT_FALSE(wall.touched);
}

TEST_F(FloorMotionTest, FromAFaceSquareAcrossTheStripTheNextStripMoveIsPlain) {
  // Both diagonal sensors see the face alike: a wall square across the strip.
  FloorMotion motion;
  EndStripThenNextToTheRight(
      motion,
      {{.diag_left = 66.0, .ahead_left = 60.0, .ahead_right = 60.0, .diag_right = 66.0}});
  RunQueue(motion);
  EXPECT_EQ(robot_.commands,
            (Commands{"close in 26.5 gap 6.0", "right", "forward 55.0"}));
  EXPECT_EQ(motion.summary().contour_moves, 0);
}

TEST_F(FloorMotionTest, AContactOnTheWayFromAStripEndClosedInOnIsTriedAgainFromTheLine) {
  // Closed in 26.5 mm past the cell's centre, the plain move to the next strip
  // bumps after 10 mm (a wall's end beside the way, which the sensors did not see):
  // what it met need not be in the next cell. The robot turns back along the strip
  // and drives to its cell's centre; the move is planned again from there. A second
  // contact from the same cell is the next cell's.
  FloorMotion motion;
  EndStripThenNextToTheRight(
      motion,
      {{.diag_left = 66.0, .ahead_left = 60.0, .ahead_right = 60.0, .diag_right = 66.0}});
  RunMoves(motion, 2);  // the close-in and the turn
  robot_.stop_after = 10.0;
  robot_.stop_once = true;
  RunQueue(motion);
  ASSERT_TRUE(c_.off_centre);
  c_.planned = c_.pose;
  EXPECT_TRUE(motion.QueueAfterContact(c_));
  EXPECT_EQ(motion.summary().off_line_contacts, 1);
  RunQueue(motion);
  EXPECT_EQ(robot_.commands, (Commands{"close in 26.5 gap 6.0", "right", "forward 55.0",
                                       "right", "forward 26.5"}));
  EXPECT_FALSE(c_.off_centre);
  EXPECT_FALSE(c_.lattice.fixed_row);
  // From the line, a contact is the cell ahead's.
  EXPECT_FALSE(motion.QueueAfterContact(c_));
}

// A face at an angle: the right diagonal sensor sees it far nearer than the left.
constexpr Seen kFaceAtAnAngle{
    .diag_left = 90.0, .ahead_left = 60.0, .ahead_right = 58.0, .diag_right = 45.0};

TEST_F(FloorMotionTest, AWallTheSideSensorDoesNotSeeBesideIsNotFollowed) {
  // The same face at an angle, but turned, the side sensor sees nothing beside: a
  // plain move to the next cell's centre.
  FloorMotion motion;
  EndStripThenNextToTheRight(motion, {kFaceAtAnAngle, {}});
  RunQueue(motion);
  EXPECT_EQ(robot_.commands,
            (Commands{"close in 24.5 gap 6.0", "right", "forward 55.0"}));
  EXPECT_EQ(motion.summary().contour_moves, 0);
}

TEST_F(FloorMotionTest, AContourMoveCutShortIsFinishedFromTheRowsLine) {
  // A face at an angle (the right diagonal sees it far nearer than the left): the
  // robot closes in 24.5 mm past its cell's centre. The contour move, allowed 25 mm
  // more towards the wall (to 0.9 strip steps past the row's line), bumps after
  // 10 mm, the whole 25 mm nearer it (this robot takes its shift at once); the robot
  // steps back those 49.5 mm onto the row's line (turn, forward, turn) and goes the
  // other 45 mm to the next cell's centre.
  FloorMotion motion;
  // Turned, the wall beside it on the left.
  EndStripThenNextToTheRight(motion, {kFaceAtAnAngle, {.left = 35.0}});
  RunMoves(motion, 2);  // the close-in and the turn
  robot_.stop_after = 10.0;
  robot_.stop_once = true;
  const Move next = c_.queue.front();
  c_.queue.pop_front();
  const StripMotion::Executed done = motion.Execute(robot_, next, c_);
  EXPECT_TRUE(done.cell_move);
  EXPECT_EQ(robot_.commands, (Commands{"close in 24.5 gap 6.0", "right",
                                       "follow wall 55.0 left gap 6.0 shift 25.0",
                                       "right", "forward 49.5", "left", "forward 45.0"}));
  EXPECT_EQ(motion.summary().contour_contacts, 1);
  EXPECT_FALSE(c_.lattice.fixed_row);
}

TEST_F(FloorMotionTest, AnObstacleToTheLeftOfTheStripIsBypassedOnTheRight) {
  belief_.SetState({1, 0}, CellState::kObstacle);
  // Seen ahead and at 45 degrees on the left only; then nothing: the way past is
  // clear, and once a cell on, nothing is beside on the left.
  Script({{.diag_left = 60.0, .ahead_left = 55.0}, {}});
  FloorMotionOptions o;
  o.bypass_obstacles = true;
  FloorMotion motion(o);
  ASSERT_TRUE(motion.QueueStripEnd(c_, {1, 0}));  // the strip goes on
  ASSERT_EQ(Queued(), std::vector<MoveKind>{MoveKind::kBypass});
  EXPECT_EQ(c_.queue.front().side, -1);
  RunQueue(motion);
  // Half a strip step to the right, a cell on following the obstacle on the left,
  // back onto the line.
  EXPECT_EQ(robot_.commands, (Commands{"right", "forward 27.5", "left",
                                       "follow wall 55.0 left gap 8.0 shift 0.0", "left",
                                       "forward 27.5", "right"}));
  EXPECT_NEAR(robot_.pose.x, kDx, 1e-9);
  EXPECT_NEAR(robot_.pose.y, 0.0, 1e-9);
  EXPECT_EQ(host_.visited, (std::vector<CellIndex>{{1, 0}}));  // the strip's now
  EXPECT_EQ(c_.strip.run.hi, 1);
  EXPECT_EQ(motion.summary().bypasses, 1);
  EXPECT_EQ(motion.summary().bypasses_abandoned, 0);
}

TEST_F(FloorMotionTest, ABypassWithNoWayPastComesBackAndTheStripEnds) {
  belief_.SetState({1, 0}, CellState::kObstacle);
  // Stepped aside, the forward sensors see something ahead there too.
  Script({{.diag_left = 60.0, .ahead_left = 55.0}, {.ahead_right = 40.0}, {}});
  FloorMotionOptions o;
  o.bypass_obstacles = true;
  FloorMotion motion(o);
  ASSERT_TRUE(motion.QueueStripEnd(c_, {1, 0}));
  RunQueue(motion);
  EXPECT_EQ(robot_.commands,
            (Commands{"right", "forward 27.5", "left", "left", "forward 27.5", "right"}));
  EXPECT_NEAR(robot_.pose.x, 0.0, 1e-9);
  EXPECT_NEAR(robot_.pose.y, 0.0, 1e-9);
  EXPECT_TRUE(host_.visited.empty());
  EXPECT_EQ(motion.summary().bypasses_abandoned, 1);
  EXPECT_EQ(c_.strip.bypass_tried_at, 0);
  // Not tried again at this row: the strip end is approached instead.
  robot_.Sense(&c_.readings);
  EXPECT_FALSE(motion.QueueStripEnd(c_, {1, 0}));
}

TEST_F(FloorMotionTest, AFaceAcrossTheStripIsNotBypassed) {
  belief_.SetState({1, 0}, CellState::kObstacle);
  Script(
      {{.diag_left = 70.0, .ahead_left = 55.0, .ahead_right = 55.0, .diag_right = 70.0}});
  FloorMotionOptions o;
  o.bypass_obstacles = true;
  FloorMotion motion(o);
  EXPECT_FALSE(motion.QueueStripEnd(c_, {1, 0}));
  EXPECT_EQ(Queued(), std::vector<MoveKind>{MoveKind::kCloseIn});
}

TEST_F(FloorMotionTest, AStripAlongAWallIsDrivenBackInTheBandItLeaves) {
  // A strip of four cells, the robot at its +u end, a wall in the cells to its
  // right (the sweep side) all along; the right sensor reads 50 mm: a band of
  // 50 - 27.5 - 8 = 14.5 mm between its disc and the wall gap.
  c_.strip.run = {0, 0, 3};
  c_.pose = c_.planned = {{3, 0}, 0};
  robot_.pose.x = 3 * kDx;
  for (int u = 0; u <= 3; ++u) belief_.SetState({u, -1}, CellState::kObstacle);
  Script({{.right = 50.0}});
  FloorMotion motion;
  ASSERT_TRUE(motion.QueueStripDone(c_));
  EXPECT_EQ(Queued(), (std::vector<MoveKind>{MoveKind::kTurnLeft, MoveKind::kTurnLeft,
                                             MoveKind::kShiftAcross, MoveKind::kBandMove,
                                             MoveKind::kBandMove, MoveKind::kBandMove,
                                             MoveKind::kBackToLine}));
  EXPECT_NEAR(c_.queue[2].distance, 14.5, 1e-9);
  EXPECT_EQ(c_.queue[2].side, 1);  // turned round, the wall is on the left
  EXPECT_TRUE(c_.strip.band_passed);
  EXPECT_EQ(motion.summary().band_passes, 1);
  EXPECT_FALSE(motion.QueueStripDone(c_)) << "a strip is driven back once";
}

TEST_F(FloorMotionTest, ANarrowBandIsNotDrivenBack) {
  c_.strip.run = {0, 0, 3};
  c_.pose = c_.planned = {{3, 0}, 0};
  for (int u = 0; u <= 3; ++u) belief_.SetState({u, -1}, CellState::kObstacle);
  Script({{.right = 40.0}});  // 4.5 mm: under 0.1 strip steps
  FloorMotion motion;
  EXPECT_FALSE(motion.QueueStripDone(c_));
}

TEST_F(FloorMotionTest, AnObstacleBesideTheNextCellIsFollowedOnItsSide) {
  belief_.SetState({1, -1}, CellState::kObstacle);
  Script({{}});
  FloorMotion motion;
  motion.QueueStripMove(c_, {1, 0}, 0);
  ASSERT_EQ(Queued(), std::vector<MoveKind>{MoveKind::kFollowWall});
  EXPECT_EQ(c_.queue.front().side, -1);
  RunQueue(motion);
  // On to the next cell's centre; no nearer the wall than the line: the cell on the
  // other side is open.
  EXPECT_EQ(robot_.commands, (Commands{"follow wall 55.0 right gap 8.0 shift 0.0"}));
  EXPECT_EQ(motion.summary().wall_follows, 1);
}

TEST_F(FloorMotionTest, BetweenTwoWallsTheRobotMayGoHalfACellTowardsOne) {
  belief_.SetState({1, -1}, CellState::kObstacle);
  belief_.SetState({1, 1}, CellState::kObstacle);
  Script({{}});
  FloorMotion motion;
  motion.QueueStripMove(c_, {1, 0}, 0);
  RunQueue(motion);
  EXPECT_EQ(robot_.commands, (Commands{"follow wall 55.0 right gap 8.0 shift 24.8"}));
}

TEST_F(FloorMotionTest, WithNothingKnownBesideTheMoveIsPlainForward) {
  Script({{.right = 70.0}});  // seen, but not in the map cells beside
  FloorMotion motion;
  motion.QueueStripMove(c_, {1, 0}, 0);
  ASSERT_EQ(Queued(), std::vector<MoveKind>{MoveKind::kForward});
  RunQueue(motion);
  EXPECT_EQ(robot_.commands, (Commands{"forward 55.0"}));
  EXPECT_EQ(motion.summary().wall_follows, 0);
}

TEST_F(FloorMotionTest, WithoutWallFollowingNoWallIsFollowed) {
  belief_.SetState({1, -1}, CellState::kObstacle);
  Script({{}});
  FloorMotionOptions o;
  o.follow_side_walls = false;
  FloorMotion motion(o);
  motion.QueueStripMove(c_, {1, 0}, 0);
  EXPECT_EQ(Queued(), std::vector<MoveKind>{MoveKind::kForward});
}

TEST_F(FloorMotionTest, AWallBesideTheStartLaysTheLatticeAWallGapFromIt) {
  // The wall on the left (the side the sweep leaves behind) 45 mm from the centre:
  // the first strip's line 45 - 27.5 - 8 = 9.5 mm nearer it than the start.
  Script({{.left = 45.0}});
  FloorMotion motion;
  motion.LayLattice(robot_, c_);
  EXPECT_NEAR(c_.lattice.origin().y, 9.5, 1e-9);
  EXPECT_NEAR(c_.lattice.origin().x, 0.0, 1e-9);
  c_.pose = c_.lattice.PoseOf(robot_.Odometry());
  EXPECT_EQ(c_.pose.cell, (CellIndex{0, 0}));
  motion.QueueStart(c_);
  EXPECT_EQ(Queued(), std::vector<MoveKind>{MoveKind::kBackToLine});
  RunQueue(motion);
  EXPECT_EQ(robot_.commands, (Commands{"left", "forward 9.5", "right"}));
}

TEST_F(FloorMotionTest, OptionsOutOfRangeAreRefused) {
  FloorMotionOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.bypass_shift = 0.7;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("bypass shift"), std::string::npos);
  o = {};
  o.wall_gap = -1;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace topocover
