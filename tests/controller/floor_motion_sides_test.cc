// FloorMotion beside obstacles, each on a scripted robot (floor_motion_fixture.h):
// bypasses, band passes, wall following, the lattice laid by a wall, its options.
#include "floor_motion_fixture.h"

namespace topocover::floor_motion_test {
namespace {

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
}  // namespace topocover::floor_motion_test
