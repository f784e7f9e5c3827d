// The robot interface on the emulated Khepera, end to end over a pty.
#include "topocover/khepera/khepera_robot.h"

#include "topocover/khepera/emulator.h"

#include <gtest/gtest.h>

#include <numbers>

namespace topocover::khepera {
namespace {

struct Rig {
  std::unique_ptr<Emulator> emulator;
  std::unique_ptr<SerialTransport> transport;
  std::unique_ptr<KheperaRobot> robot;
  Emulator* operator->() { return emulator.get(); }
};

Rig Connect(Pose2d start) {
  const KheperaWorld w = BoxWorld(600, 600);
  EmulatorOptions eo;
  eo.speedup = 20;
  eo.baud = 115200;
  Rig r;
  r.emulator = Emulator::Open(KheperaModel(w, start), eo).value();
  r.emulator->Start();
  SerialOptions so;
  so.baud = 115200;
  r.transport = SerialTransport::Open(r.emulator->slave_path(), so).value();
  Result<std::unique_ptr<KheperaRobot>> robot = KheperaRobot::Connect(r.transport.get());
  EXPECT_TRUE(robot.ok()) << robot.error().ToString();
  r.robot = std::move(robot).value();
  return r;
}

TEST(KheperaRobot, DescribesItselfInMillimetres) {
  Rig rig = Connect({300, 300, 0});
  const RobotDescription& d = rig.robot->Description();
  EXPECT_EQ(d.length_unit, "mm");
  EXPECT_EQ(d.body_diameter, 55.0);
  ASSERT_EQ(d.sensors.size(), 8u);
  EXPECT_NEAR(d.sensors[0].bearing_rad, std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(d.sensors[6].bearing_rad, std::numbers::pi, 1e-9);
}

TEST(KheperaRobot, ForwardAndTurnsFollowTheEncoders) {
  Rig rig = Connect({300, 100, std::numbers::pi / 2});
  const MotionOutcome f = rig.robot->Forward(110);
  EXPECT_FALSE(f.bumped);
  // It stops once the encoders pass the target: a little beyond it, by how far the
  // robot rolls during one poll (more on a loaded machine).
  EXPECT_GE(f.achieved, 108);
  EXPECT_LE(f.achieved, 135);
  EXPECT_NEAR(rig.robot->Odometry().x, f.achieved,
              1.0);  // x is forward in the start frame
  const MotionOutcome t = rig.robot->TurnLeft();
  EXPECT_NEAR(t.achieved, std::numbers::pi / 2, 0.02);
  EXPECT_NEAR(rig.robot->Odometry().theta, std::numbers::pi / 2, 0.02);
  EXPECT_FALSE(rig.robot->link_error().has_value());
}

TEST(KheperaRobot, SeesAWallAheadAndBumpsIntoIt) {
  Rig rig = Connect({300, 530, std::numbers::pi / 2});
  std::vector<RangeReading> r;
  rig.robot->Sense(&r);
  ASSERT_EQ(r.size(), 8u);
  ASSERT_TRUE(r[2].distance.has_value());
  EXPECT_NEAR(*r[2].distance, 70, 10);  // wall at 600, centre at 530
  EXPECT_FALSE(r[6].distance.has_value());
  const MotionOutcome f = rig.robot->Forward(200);
  EXPECT_TRUE(f.bumped);
  EXPECT_TRUE(rig.robot->LastMoveBumped());
  EXPECT_LT(f.achieved, 60);
}

TEST(KheperaRobot, ReadingToDistanceInvertsTheCurve) {
  EXPECT_NEAR(*KheperaRobot::ReadingToDistance(450, 120), 20, 0.1);
  EXPECT_NEAR(*KheperaRobot::ReadingToDistance(275, 120), 30, 0.1);
  EXPECT_FALSE(KheperaRobot::ReadingToDistance(100, 120).has_value());
}

}  // namespace
}  // namespace topocover::khepera
