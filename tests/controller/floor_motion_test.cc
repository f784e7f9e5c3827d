// FloorMotion's strip ends, each on a scripted robot (floor_motion_fixture.h): faces
// and posts closed in on, walls at an angle, next-strip moves along them, contacts on
// the way.
#include "floor_motion_fixture.h"

namespace topocover::floor_motion_test {
namespace {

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

TEST_F(FloorMotionTest, APostWithNoRoomBeforeItIsNotApproachedAndNothingIsSensedAgain) {
  // 31 mm ahead: the body would have half a millimetre before the 3 mm round gap.
  // The robot does not move, so its readings stand (the script's second entry is
  // not taken).
  Script({{.ahead_left = 31.0}, {.ahead_left = 99.0}});
  FloorMotion motion;
  motion.QueueStripEnd(c_, {1, 0});
  RunQueue(motion);
  EXPECT_TRUE(robot_.commands.empty());
  EXPECT_EQ(motion.summary().approaches, 0);
  ASSERT_TRUE(c_.readings[2].distance);
  EXPECT_EQ(*c_.readings[2].distance, 31.0);
  EXPECT_FALSE(c_.off_centre);
}

TEST_F(FloorMotionTest, AStripEnteredFromTheSideClosesInOnTheObstacleBehindItFirst) {
  // Come to the next strip on the right (facing -v) at its cell's centre, three
  // cells to drive along +u and the cell along -u blocked: the robot turns to face
  // that obstacle and closes in on it, as it would at the strip's far end, before
  // driving the strip.
  belief_.SetState({-1, 0}, CellState::kObstacle);
  c_.pose = c_.planned = {{0, 0}, 3};
  robot_.pose.theta = -std::numbers::pi / 2;
  Script({{}, {kSquareFace}});
  FloorMotion motion;
  motion.QueueStripStart(c_, 3, 0, /*after_travel=*/false);
  ASSERT_EQ(Queued(), (std::vector<MoveKind>{MoveKind::kTurnRight, MoveKind::kCloseIn}));
  RunMoves(motion, 1);  // the turn, after which the controller senses
  host_.Sense(robot_);
  RunQueue(motion);
  EXPECT_EQ(robot_.commands, (Commands{"right", "close in 26.5 gap 6.0"}));
  EXPECT_EQ(motion.summary().approaches, 1);
}

TEST_F(FloorMotionTest,
       AStripEnteredFromTheSideDoesNotApproachWhatOnlyAForwardSensorSees) {
  // Come through a gap, the wall behind runs away beside the strip's line, seen edge
  // on: the left forward sensor reads its face 54 mm off, the left 45 degree sensor
  // nothing (the wall's end stands beside the body's front, where no field reaches).
  // The robot turns to it and stays.
  FloorMotion motion;
  EnterStripFromTheSideFacingBack(motion, {.ahead_left = 54.0, .ahead_right = 83.0});
  EXPECT_EQ(robot_.commands, (Commands{"right"}));
  EXPECT_EQ(motion.summary().approaches, 0);
}

TEST_F(FloorMotionTest, AStripEnteredFromTheSideApproachesAWallAtAnAngleItsFlankSees) {
  // The same, but the left 45 degree sensor sees the obstacle too: a wall at an
  // angle, approached as at a strip's far end.
  FloorMotion motion;
  EnterStripFromTheSideFacingBack(
      motion, {.diag_left = 60.0, .ahead_left = 54.0, .ahead_right = 83.0});
  ASSERT_GE(robot_.commands.size(), 2u);
  EXPECT_EQ(robot_.commands[0], "right");
  EXPECT_EQ(robot_.commands[1].substr(0, 8), "forward ");
  EXPECT_EQ(motion.summary().approaches, 1);
}

TEST_F(FloorMotionTest, AStripEnteredFromTheSideApproachesAnObstacleNoSensorReachesYet) {
  // The belief holds the cell behind blocked, but no sensor sees anything from the
  // cell's centre: no wall's end stands before the body's front (a forward field
  // would reach it), so the robot goes as far as the forward sensors' reach leaves
  // room for, in steps, and comes back.
  FloorMotion motion;
  EnterStripFromTheSideFacingBack(motion, {});
  ASSERT_GE(robot_.commands.size(), 2u);
  EXPECT_EQ(robot_.commands[0], "right");
  EXPECT_EQ(robot_.commands[1].substr(0, 8), "forward ");
  EXPECT_EQ(motion.summary().approaches, 1);
}

TEST_F(FloorMotionTest, AStripWithNothingToDriveIsNotClosedInOnUnlessTravelledTo) {
  // After a next-strip move the next move is sideways again: closing in first would
  // set it out off the row's line. After a travel the robot closes in as before.
  belief_.SetState({-1, 0}, CellState::kObstacle);
  FloorMotion motion;
  motion.QueueStripStart(c_, 0, 0, /*after_travel=*/false);
  EXPECT_TRUE(c_.queue.empty());
  motion.QueueStripStart(c_, 0, 0, /*after_travel=*/true);
  EXPECT_EQ(Queued(), (std::vector<MoveKind>{MoveKind::kTurnLeft, MoveKind::kTurnLeft,
                                             MoveKind::kCloseIn}));
}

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
  EndStripThenNextToTheRight(motion, {kSquareFace});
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
  EndStripThenBumpOnTheWayRight(motion, {kSquareFace});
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
  EndStripThenBumpOnTheWayRight(motion, {kFaceAtAnAngle, {.left = 35.0}});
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

}  // namespace
}  // namespace topocover::floor_motion_test
