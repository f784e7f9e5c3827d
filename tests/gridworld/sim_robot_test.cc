#include "topocover/gridworld/sim_robot.h"

#include "topocover/environment/environment_format.h"

#include <gtest/gtest.h>

#include <numbers>

namespace topocover {
namespace {

GridWorld Room(std::string_view text) {
  Result<Environment> env = ParseEnvironment(text, "room.env");
  EXPECT_TRUE(env.ok());
  Result<WorldMap> map = Rasterize(*env);
  EXPECT_TRUE(map.ok());
  Result<GridWorld> w = GridWorld::Create(std::move(*map));
  EXPECT_TRUE(w.ok()) << w.error().ToString();
  return std::move(*w);
}

TEST(SimRobot, MovesOneCellAlongItsHeadingAndTurnsInPlace) {
  const GridWorld w = Room("size 10 10\nstart 3 3 N\n");
  SimRobot r(w);
  EXPECT_FALSE(r.Forward(1).bumped);
  EXPECT_EQ(r.cell(), (CellIndex{3, 4}));
  r.TurnRight();
  EXPECT_EQ(r.heading(), Heading::kEast);
  r.Forward(1);
  EXPECT_EQ(r.cell(), (CellIndex{4, 4}));
  r.TurnLeft();
  r.TurnLeft();
  EXPECT_EQ(r.heading(), Heading::kWest);
  EXPECT_EQ(r.counters().forward_moves, 2);
  EXPECT_EQ(r.counters().turns, 3);
  EXPECT_EQ(r.counters().commands, 5);
}

TEST(SimRobot, TurnsByTheNearestQuarterOfAnyAngle) {
  const GridWorld w = Room("size 10 10\nstart 3 3 N\n");
  SimRobot r(w);
  EXPECT_FALSE(r.Description().turns_any_angle);
  EXPECT_NEAR(r.TurnBy(1.2).achieved, std::numbers::pi / 2,
              1e-12);  // 69 degrees: one left
  EXPECT_EQ(r.heading(), Heading::kWest);
  EXPECT_NEAR(r.TurnBy(-2.5).achieved, -std::numbers::pi,
              1e-12);  // 143 degrees: two right
  EXPECT_EQ(r.heading(), Heading::kEast);
  EXPECT_NEAR(r.TurnBy(0.7).achieved, 0.0, 1e-12);  // 40 degrees: none
  EXPECT_EQ(r.heading(), Heading::kEast);
  EXPECT_EQ(r.counters().turns, 3);
}

TEST(SimRobot, ForwardIntoACellWithoutClearanceIsABumpAndNotExecuted) {
  const GridWorld w = Room("size 10 10\nstart 2 7 N\n");  // row 8 touches the border
  SimRobot r(w);
  const MotionOutcome m = r.Forward(1);
  EXPECT_TRUE(m.bumped);
  EXPECT_EQ(m.achieved, 0.0);
  EXPECT_TRUE(r.LastMoveBumped());
  EXPECT_EQ(r.cell(), (CellIndex{2, 7}));
  EXPECT_EQ(r.counters().bumps, 1);
  EXPECT_EQ(r.counters().forward_moves, 0);
  r.TurnRight();
  EXPECT_FALSE(r.LastMoveBumped());
}

TEST(SimRobot, MultiCellForwardStopsAtTheFirstBlockedCell) {
  const GridWorld w = Room("size 10 10\nstart 2 2 E\n");
  SimRobot r(w);
  const MotionOutcome m = r.Forward(10);
  EXPECT_TRUE(m.bumped);
  EXPECT_EQ(m.achieved, 5.0);  // x = 2 .. 7
  EXPECT_EQ(r.cell(), (CellIndex{7, 2}));
}

TEST(SimRobot, VisitsCountTheStartOnceAndEveryArrival) {
  const GridWorld w = Room("size 10 10\nstart 3 3 N\n");
  SimRobot r(w);
  EXPECT_EQ(r.visits()(3, 3), 1u);
  r.Forward(1);
  r.TurnLeft();
  r.TurnLeft();
  r.Forward(1);
  EXPECT_EQ(r.visits()(3, 3), 2u);
  EXPECT_EQ(r.visits()(3, 4), 1u);
}

TEST(SimRobot, OdometryIsThePoseInItsOwnStartFrame) {
  const GridWorld w = Room("size 12 12\nstart 4 4 E\n");
  SimRobot r(w);
  EXPECT_EQ(r.Odometry(), (Pose2d{0, 0, 0}));
  r.Forward(2);  // east = forward
  r.TurnLeft();  // now north = left of start
  r.Forward(3);
  const Pose2d p = r.Odometry();
  EXPECT_DOUBLE_EQ(p.x, 2.0);
  EXPECT_DOUBLE_EQ(p.y, 3.0);
  EXPECT_NEAR(p.theta, std::numbers::pi / 2, 1e-12);
}

TEST(SimRobot, DescribesEightSectorSensorsInCells) {
  const GridWorld w = Room("size 10 10\n");
  SimRobot r(w, SimRobotOptions{3.0});
  const RobotDescription& d = r.Description();
  EXPECT_EQ(d.length_unit, "cell");
  EXPECT_EQ(d.body_diameter, 1.0);
  ASSERT_EQ(d.sensors.size(), 8u);
  EXPECT_NEAR(d.sensors[0].bearing_rad, std::numbers::pi / 8, 1e-12);  // 0 to 45
  EXPECT_NEAR(d.sensors[2].bearing_rad, 5 * std::numbers::pi / 8, 1e-12);
  EXPECT_NEAR(d.sensors[0].half_width_rad, std::numbers::pi / 8, 1e-12);
  EXPECT_EQ(d.sensors[5].max_range, 3.0);
  std::vector<RangeReading> readings;
  r.Sense(&readings);
  EXPECT_EQ(readings.size(), 8u);
}

TEST(SimRobotOptions, RejectsNonsenseRanges) {
  std::string why;
  EXPECT_FALSE((SimRobotOptions{0.5}).IsValid(&why));
  EXPECT_FALSE((SimRobotOptions{std::nan("")}).IsValid(&why));
  EXPECT_TRUE((SimRobotOptions{3}).IsValid(&why));
}

}  // namespace
}  // namespace topocover
