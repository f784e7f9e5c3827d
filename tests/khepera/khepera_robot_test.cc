// The robot interface on the emulated Khepera, end to end over a pty.
#include "topocover/khepera/khepera_robot.h"

#include "topocover/khepera/emulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace topocover::khepera {
namespace {

struct Rig {
  std::unique_ptr<Emulator> emulator;
  std::unique_ptr<SerialTransport> transport;
  std::unique_ptr<KheperaRobot> robot;
  Emulator* operator->() { return emulator.get(); }
};

Rig Connect(Pose2d start, const std::string& truth_path = "") {
  const KheperaWorld w = BoxWorld(600, 600);
  EmulatorOptions eo;
  eo.speedup = 20;
  eo.baud = 115200;
  eo.truth_path = truth_path;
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

// The true pose at the end of the emulator's truth file (x_mm, y_mm, theta_rad).
Pose2d LastTruth(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::replace(last.begin(), last.end(), ',', ' ');
  std::istringstream fields(last);
  double t = 0;
  Pose2d p;
  fields >> t >> p.x >> p.y >> p.theta;
  return p;
}

std::string TruthFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("topocover_" + name + ".csv"))
      .string();
}

// Wall following: heading north 60 mm from the west wall (on its left), the robot
// moves sideways until its body is the gap from the wall and ends facing north.
TEST(KheperaRobot, FollowsAWallBesideItToTheGap) {
  const std::string truth = TruthFile("follow_gap");
  Rig rig = Connect({60, 200, std::numbers::pi / 2}, truth);
  const MotionOutcome f = rig.robot->FollowWall(165, +1, 8.0, 40.0);
  EXPECT_FALSE(f.bumped);
  EXPECT_NEAR(f.achieved, 165, 8);  // along the start heading
  const Pose2d odo = rig.robot->Odometry();
  EXPECT_NEAR(odo.y, 60 - 27.5 - 8, 3.0);  // to the left in the start frame
  EXPECT_NEAR(odo.theta, 0, DegToRad(1.5));
  rig.emulator->Stop();
  const Pose2d real = LastTruth(truth);
  EXPECT_NEAR(real.x, 27.5 + 8, 3.0);  // the body 8 mm from the wall at x = 0
  EXPECT_NEAR(real.theta, std::numbers::pi / 2, DegToRad(1.5));
  EXPECT_FALSE(rig.robot->link_error().has_value());
}

// A turn by 30 degrees and one back by 100: the body turns by each, the truth says so
// (the emulator's pose), to the driver's turn tolerance; then a quarter turn left ends
// on the start frame's quarter (snap_turns).
TEST(KheperaRobot, TurnsByAnyAngle) {
  const std::string truth = TruthFile("turn_by");
  Rig rig = Connect({300, 300, std::numbers::pi / 2}, truth);
  EXPECT_TRUE(rig.robot->Description().turns_any_angle);
  const double tolerance = DegToRad(KheperaRobotOptions{}.turn_tolerance_deg) + 0.005;
  const MotionOutcome a = rig.robot->TurnBy(DegToRad(30));
  EXPECT_NEAR(a.achieved, DegToRad(30), tolerance);
  EXPECT_NEAR(rig.robot->Odometry().theta, DegToRad(30), tolerance);
  const MotionOutcome b = rig.robot->TurnBy(DegToRad(-100));
  EXPECT_NEAR(b.achieved, DegToRad(-100), tolerance);
  EXPECT_NEAR(rig.robot->Odometry().theta, DegToRad(-70), 2 * tolerance);
  rig.robot->TurnLeft();  // to the nearest quarter past -70 + 90: 0
  EXPECT_NEAR(rig.robot->Odometry().theta, 0.0, tolerance);
  rig.emulator->Stop();
  EXPECT_NEAR(LastTruth(truth).theta, std::numbers::pi / 2, tolerance);
  EXPECT_NEAR(LastTruth(truth).x, 300, 1.0);  // in place
  EXPECT_FALSE(rig.robot->link_error().has_value());
}

// It never goes farther sideways than it is allowed, and with no room allowed it
// keeps its line, on either side.
TEST(KheperaRobot, FollowingAWallKeepsToTheAllowedShift) {
  {
    Rig rig = Connect({60, 200, std::numbers::pi / 2});
    rig.robot->FollowWall(165, +1, 8.0, 10.0);
    EXPECT_NEAR(rig.robot->Odometry().y, 10.0, 2.5);
  }
  {
    const std::string truth = TruthFile("follow_keep");
    Rig rig = Connect({560, 200, std::numbers::pi / 2}, truth);  // east wall on the right
    rig.robot->FollowWall(165, -1, 8.0, 0.0);  // no shift towards the wall
    EXPECT_NEAR(rig.robot->Odometry().y, 0.0, 2.0);
    rig.emulator->Stop();
    EXPECT_NEAR(LastTruth(truth).x, 560, 2.5);
  }
}

// Closing in: a wall 40 mm ahead of the body; a Forward stops at the contact
// reading about 7 mm from it, CloseIn goes on by odometry to the gap asked for.
TEST(KheperaRobot, ClosesInOnAWallAheadNearerThanTheContactStop) {
  for (const double gap : {3.0, 1.5}) {
    const std::string truth = TruthFile("close_in");
    Rig rig = Connect({300, 600 - 27.5 - 40, std::numbers::pi / 2}, truth);
    const MotionOutcome m = rig.robot->CloseIn(40 - gap, gap);
    EXPECT_FALSE(m.bumped);
    EXPECT_NEAR(m.achieved, 40 - gap, 1.5);
    rig.emulator->Stop();
    const Pose2d real = LastTruth(truth);
    EXPECT_NEAR(600 - 27.5 - real.y, gap, 1.2) << "gap asked " << gap;
    EXPECT_FALSE(rig.robot->link_error().has_value());
  }
  {
    // A Forward of the same length stops at the contact reading, farther off.
    const std::string truth = TruthFile("close_in_forward");
    Rig rig = Connect({300, 600 - 27.5 - 40, std::numbers::pi / 2}, truth);
    EXPECT_TRUE(rig.robot->Forward(37).bumped);
    rig.emulator->Stop();
    EXPECT_GT(600 - 27.5 - LastTruth(truth).y, 5.0);
  }
}

TEST(KheperaRobot, OptionsOutOfRangeAreNamed) {
  std::string why;
  EXPECT_TRUE(KheperaRobotOptions{}.IsValid(&why)) << why;
  KheperaRobotOptions o;
  o.forward_speed = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("forward_speed"), std::string::npos) << why;
  EXPECT_NE(why.find("1 to 127"), std::string::npos) << why;
  o = {};
  o.follow_max_delta = o.forward_speed;  // the wheels could stop or turn backwards
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("follow_max_delta"), std::string::npos) << why;
  o = {};
  o.close_in_agree_mm = std::nan("");
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("close_in_agree_mm"), std::string::npos) << why;
}

TEST(KheperaRobot, ReadingToDistanceInvertsTheCurve) {
  EXPECT_NEAR(*KheperaRobot::ReadingToDistance(450, 120), 20, 0.1);
  EXPECT_NEAR(*KheperaRobot::ReadingToDistance(275, 120), 30, 0.1);
  EXPECT_FALSE(KheperaRobot::ReadingToDistance(100, 120).has_value());
}

}  // namespace
}  // namespace topocover::khepera
