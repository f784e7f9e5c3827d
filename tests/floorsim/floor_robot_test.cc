#include "topocover/floorsim/floor_robot.h"

#include "topocover/floorsim/infrared_model.h"
#include "topocover/floorsim/laser_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace topocover::floorsim {
namespace {

constexpr double kPi = std::numbers::pi;

FloorWorld Box(double w, double h) {
  FloorWorld world;
  world.walls = {{{0, 0}, {w, 0}}, {{w, 0}, {w, h}}, {{w, h}, {0, h}}, {{0, h}, {0, 0}}};
  return world;
}

std::unique_ptr<RangeSensorModel> ExactLaser() {
  LaserOptions o;
  o.sigma_mm = 0;
  o.quantum_mm = 0;
  return std::make_unique<LaserModel>(o);
}

TEST(FloorRobot, DescribesItsBodyAndItsSensorsInMillimetres) {
  const FloorWorld w = Box(600, 600);
  FloorRobot robot(w, {300, 300, 0}, std::make_unique<InfraredModel>());
  EXPECT_EQ(robot.Description().length_unit, "mm");
  EXPECT_DOUBLE_EQ(robot.Description().body_diameter, 55);
  EXPECT_EQ(robot.Description().sensors.size(), 8u);
}

TEST(FloorRobot, AForwardMoveStopsWhereTheBodyTouchesTheWall) {
  const FloorWorld w = Box(600, 600);
  FloorRobot robot(w, {100, 300, 0}, ExactLaser());
  const MotionOutcome m = robot.Forward(1000);
  EXPECT_TRUE(m.bumped);
  EXPECT_TRUE(robot.LastMoveBumped());
  EXPECT_NEAR(robot.pose().x, 600 - 27.5, 0.02);
  EXPECT_NEAR(m.achieved, 472.5, 0.02);
  EXPECT_EQ(robot.contacts(), 1);
  // Without noise the odometry is the truth in the start frame.
  EXPECT_NEAR(robot.Odometry().x, m.achieved, 1e-9);
  EXPECT_NEAR(robot.Odometry().y, 0, 1e-9);
}

TEST(FloorRobot, TurnsAQuarterAndTheOdometryFollows) {
  const FloorWorld w = Box(600, 600);
  FloorRobot robot(w, {300, 300, kPi / 2}, ExactLaser());
  robot.TurnLeft();
  EXPECT_NEAR(robot.pose().theta, kPi, 1e-12);
  robot.Forward(100);
  EXPECT_NEAR(robot.pose().x, 200, 1e-9);
  EXPECT_NEAR(robot.Odometry().y, 100, 1e-9);  // the start frame's left
  robot.TurnRight();
  robot.TurnRight();
  EXPECT_NEAR(robot.Odometry().theta, -kPi / 2, 1e-12);
}

TEST(FloorRobot, TurnsByAnyAngleAndTheOdometryFollows) {
  const FloorWorld w = Box(600, 600);
  FloorRobot robot(w, {300, 300, kPi / 2}, ExactLaser());
  EXPECT_TRUE(robot.Description().turns_any_angle);
  EXPECT_NEAR(robot.TurnBy(kPi / 6).achieved, kPi / 6, 1e-12);
  EXPECT_NEAR(robot.pose().theta, kPi / 2 + kPi / 6, 1e-12);
  robot.Forward(100);  // along the new heading, 30 degrees left of the start's
  EXPECT_NEAR(robot.pose().x, 300 - 50, 1e-9);
  EXPECT_NEAR(robot.pose().y, 300 + 100 * std::cos(kPi / 6), 1e-9);
  EXPECT_NEAR(robot.Odometry().y, 50, 1e-9);
  // Past half a turn: the shorter way the other way.
  EXPECT_NEAR(robot.TurnBy(3 * kPi / 2).achieved, -kPi / 2, 1e-12);
  EXPECT_NEAR(robot.Odometry().theta, kPi / 6 - kPi / 2, 1e-12);
}

TEST(FloorRobot, TurnNoiseScalesWithTheAngleTurned) {
  // Each quarter turn's error is 2 degrees (one standard deviation); a turn by a
  // tenth of a quarter's angle errs by a tenth of that.
  const FloorWorld w = Box(600, 600);
  FloorRobotOptions o;
  o.turn_noise_deg = 2;
  FloorRobot robot(w, {300, 300, 0}, ExactLaser(), o);
  constexpr int kTurns = 4000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < kTurns; ++k) {
    const double before = robot.pose().theta;
    robot.TurnBy(kPi / 20);
    robot.TurnBy(-kPi /
                 20);  // the odometry back where it was; the truth off by two errors
    const double e = std::remainder(robot.pose().theta - before, 2 * kPi);
    sum += e;
    sum2 += e * e;
  }
  const double sd = std::sqrt(sum2 / kTurns - (sum / kTurns) * (sum / kTurns));
  // Two independent errors of 0.2 degrees each: sqrt(2) * 0.2 degrees, to 5%.
  EXPECT_NEAR(sd, std::sqrt(2.0) * DegToRad(0.2), 0.05 * std::sqrt(2.0) * DegToRad(0.2));
}

TEST(FloorRobot, ClosesInToTheGapItsSensorsMeasure) {
  const FloorWorld w = Box(600, 600);
  FloorRobot robot(w, {300, 300, 0}, ExactLaser());
  const MotionOutcome m = robot.CloseIn(1000, 3);
  EXPECT_FALSE(m.bumped);
  EXPECT_NEAR(robot.pose().x, 600 - 27.5 - 3, 1e-6);
}

TEST(FloorRobot, FollowsAWallBesideItToTheGapAskedFor) {
  const FloorWorld w = Box(600, 600);
  // Heading north 100 mm from the west wall: the wall is on the left, the body
  // 72.5 mm from it. Asked for 8 mm, allowed 100 mm of shift: ends 35.5 from x = 0.
  FloorRobot robot(w, {100, 100, kPi / 2}, ExactLaser());
  const MotionOutcome m = robot.FollowWall(300, +1, 8, 100);
  EXPECT_FALSE(m.bumped);
  EXPECT_NEAR(m.achieved, 300, 1e-9);
  EXPECT_NEAR(robot.pose().x, 27.5 + 8, 0.5);
  EXPECT_NEAR(robot.pose().y, 400, 1e-6);
  EXPECT_NEAR(robot.pose().theta, kPi / 2, 1e-12);
  // The shift limit holds when the wall is far: 20 mm allowed.
  FloorRobot limited(w, {100, 100, kPi / 2}, ExactLaser());
  limited.FollowWall(300, +1, 8, 20);
  EXPECT_NEAR(limited.pose().x, 80, 1e-6);
}

TEST(FloorRobot, OdometryNoiseLeavesTheTruthAndTheBeliefApart) {
  const FloorWorld w = Box(2000, 2000);
  FloorRobotOptions o;
  o.distance_noise = 0.05;
  o.turn_noise_deg = 2;
  FloorRobot robot(w, {1000, 1000, 0}, ExactLaser(), o);
  for (int k = 0; k < 4; ++k) {
    robot.Forward(500);
    robot.TurnLeft();
  }
  // The odometry believes it came back to the start; the body did not, quite.
  const Pose2d truth_in_start{robot.pose().x - 1000, robot.pose().y - 1000, 0};
  EXPECT_GT(std::hypot(truth_in_start.x - robot.Odometry().x,
                       truth_in_start.y - robot.Odometry().y),
            1.0);
}

TEST(FloorRobotOptions, RefuseABodyOrNoiseNoRobotHas) {
  std::string why;
  FloorRobotOptions o;
  EXPECT_TRUE(o.IsValid(&why));
  o.body_diameter_mm = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("diameter"), std::string::npos);
  o = {};
  o.distance_noise = -1;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace topocover::floorsim
