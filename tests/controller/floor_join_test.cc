// FloorMotion's joins along a wall at an angle, on a scripted robot
// (floor_motion_fixture.h): the next strip reached along the line through the last
// two strip ends, and the plain moves where that line is not known.
#include "floor_motion_fixture.h"

namespace topocover::floor_join_test {
namespace {

using floor_motion_test::Commands;
using floor_motion_test::FloorMotionTest;
using floor_motion_test::kDx;
using floor_motion_test::Seen;

// A face square across the strip `d` mm ahead (the diagonal sensors' fields, 30
// degrees off at their edge, see it at d / cos 30 degrees).
Seen Face(double d) {
  return {.diag_left = d / std::cos(std::numbers::pi / 6),
          .ahead_left = d,
          .ahead_right = d,
          .diag_right = d / std::cos(std::numbers::pi / 6)};
}

class FloorJoinTest : public FloorMotionTest {
 protected:
  // The strip of column 0 ended at a face 60 mm ahead: closed in 26.5 mm to the
  // 6 mm gap (26.5 + 3 mm, where the body would stand at the round approach's gap,
  // is remembered). Then the robot stands at the centre of cell (0, -1), the next
  // column to the right, facing +u, with `seen` for its readings.
  void FirstStripEndThenNextColumn(FloorMotion& motion,
                                   std::initializer_list<Seen> seen) {
    c_.turns_any_angle = true;
    Script({Face(60.0)});
    motion.QueueStripEnd(c_, {1, 0});
    RunQueue(motion);
    robot_.commands.clear();
    robot_.pose = {0.0, -kDx, 0.0};
    c_.pose = c_.planned = {{0, -1}, 0};
    c_.lattice.fixed_row.reset();
    c_.off_centre = false;
    Script(seen);
  }
  // This strip's end queued, the join to the next strip at (-1, -2) (a row back, a
  // column on to the right) and the controller's moves there: turn round, a cell
  // back, turn to the right of -u, the move across.
  void QueueEndAndNextStrip(FloorMotion& motion) {
    motion.QueueStripEnd(c_, {1, -1});
    join_queued_ = motion.QueueNextStripJoin(c_, {-1, -2});
    for (MoveKind m : {MoveKind::kTurnLeft, MoveKind::kTurnLeft, MoveKind::kForward})
      c_.queue.push_back({m, ControllerBehaviour::kWallFollow});
    c_.queue.push_back({MoveKind::kTurnLeft, ControllerBehaviour::kNextStrip});
    c_.queue.push_back({MoveKind::kForward, ControllerBehaviour::kNextStrip});
  }
  bool join_queued_ = false;
};

TEST_F(FloorJoinTest, TheNextStripIsReachedAlongTheLineThroughTheLastTwoStripEnds) {
  // This strip's face is 20 mm nearer: closed in 6.5 mm, the two strip ends lie 20
  // mm apart along the strips (the wall falls back towards the sweep). On that line
  // the next column's strip end lies 20 mm farther back, at x = -10.5; held back to
  // the 8 mm wall gap, 5 x hypot(55, 20) / 55 = 5.32 mm more, at (-15.82, -110):
  // from (6.5, -55), 59.36 mm at 112.09 degrees to the right of +u. Nothing is seen
  // that way; facing +u there the face is 35.82 mm ahead (8.32 mm past the body),
  // closed in by 5.32 mm to the 3 mm gap, where it is 30.5 mm ahead; then back along
  // the strip the 44.5 mm to the centre of cell (-1, -2).
  FloorMotion motion;
  FirstStripEndThenNextColumn(motion, {Face(40.0), {}, Face(35.82), Face(30.5)});
  QueueEndAndNextStrip(motion);
  ASSERT_TRUE(join_queued_);
  RunQueue(motion);
  EXPECT_EQ(robot_.commands,
            (Commands{"close in 6.5 gap 6.0", "turn by -112.1", "forward 59.4",
                      "turn by 112.1", "forward 5.3", "turn by 180.0", "forward 44.5"}));
  EXPECT_EQ(motion.summary().joins, 1);
  EXPECT_TRUE(c_.queue.empty());  // the controller's moves there are taken off
  EXPECT_EQ(c_.pose, (MapPose{{-1, -2}, 2}));
  EXPECT_NEAR(robot_.pose.x, -kDx, 0.1);
  EXPECT_NEAR(robot_.pose.y, -2 * kDx, 1e-9);
  EXPECT_FALSE(c_.lattice.fixed_row);
  EXPECT_FALSE(c_.off_centre);
  EXPECT_EQ(host_.visited.back(), (CellIndex{-1, -2}));
}

TEST_F(FloorJoinTest, WhereTheWayAlongTheLineIsSeenBlockedThePlainMovesRun) {
  // Turned towards the next strip's end, the forward sensors see something 40 mm on:
  // turned back, and the controller's moves run from the strip end.
  FloorMotion motion;
  FirstStripEndThenNextColumn(motion, {Face(40.0), {.ahead_left = 40.0}});
  QueueEndAndNextStrip(motion);
  RunQueue(motion);
  ASSERT_GE(robot_.commands.size(), 3u);
  EXPECT_EQ(robot_.commands[1], "turn by -112.1");
  EXPECT_EQ(robot_.commands[2], "turn by 112.1");
  EXPECT_EQ(motion.summary().joins, 0);
  EXPECT_NEAR(robot_.pose.y, -2 * kDx, 1e-9);  // across by the plain move
}

TEST_F(FloorJoinTest, AContactOnTheWayBringsTheRobotBackToTheStripEnd) {
  FloorMotion motion;
  FirstStripEndThenNextColumn(motion, {Face(40.0), {}});
  QueueEndAndNextStrip(motion);
  RunMoves(motion, 1);  // the close-in
  robot_.stop_after = 20.0;
  robot_.stop_once = true;
  const Move join = c_.queue.front();
  c_.queue.pop_front();
  motion.Execute(robot_, join, c_);
  EXPECT_EQ(robot_.commands,
            (Commands{"close in 6.5 gap 6.0", "turn by -112.1", "forward 59.4",
                      "turn by 180.0", "forward 20.0", "turn by -67.9"}));
  EXPECT_NEAR(robot_.pose.x, 6.5, 1e-9);
  EXPECT_NEAR(robot_.pose.y, -kDx, 1e-9);
  EXPECT_EQ(motion.summary().join_contacts, 1);
  EXPECT_EQ(c_.queue.size(), 5u);  // the plain moves, from there
}

TEST_F(FloorJoinTest, WithoutAStripEndInTheColumnBeforeThePlainMovesRun) {
  FloorMotion motion;
  c_.turns_any_angle = true;
  c_.pose = c_.planned = {{0, -1}, 0};
  robot_.pose = {0.0, -kDx, 0.0};
  Script({Face(40.0)});
  QueueEndAndNextStrip(motion);
  ASSERT_TRUE(join_queued_);
  RunQueue(motion);
  EXPECT_EQ(robot_.commands, (Commands{"close in 6.5 gap 6.0", "left", "left",
                                       "forward 61.5", "left", "forward 55.0"}));
  EXPECT_EQ(motion.summary().joins, 0);
}

TEST_F(FloorJoinTest, ARobotThatTurnsOnlyByQuartersIsNotJoined) {
  FloorMotion motion;
  Script({Face(40.0)});
  motion.QueueStripEnd(c_, {1, 0});
  EXPECT_FALSE(motion.QueueNextStripJoin(c_, {-1, -1}));
  c_.turns_any_angle = true;
  FloorMotionOptions off;
  off.join_along_walls = false;
  FloorMotion without(off);
  EXPECT_FALSE(without.QueueNextStripJoin(c_, {-1, -1}));
  EXPECT_TRUE(motion.QueueNextStripJoin(c_, {-1, -1}));
}

}  // namespace
}  // namespace topocover::floor_join_test
