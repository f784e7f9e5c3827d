// The fixture of FloorMotion's tests: a scripted robot whose readings are written
// by hand, whose odometry integrates the commands it is given exactly and which
// records them; a belief set by hand. Lengths in mm; the robot is a Khepera (55 mm
// across) on 55 mm map cells.
#pragma once

#include "topocover/controller/floor_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <initializer_list>
#include <numbers>
#include <string>
#include <vector>

namespace topocover::floor_motion_test {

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
  MotionOutcome TurnBy(double radians) override {
    commands.push_back("turn by " + Mm(radians * 180.0 / std::numbers::pi));
    pose.theta += radians;
    bumped_ = false;
    return {radians, false};
  }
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
  // As EndStripThenNextToTheRight, then the close-in and the turn run; the move to
  // the next strip, left queued, will bump after 10 mm.
  void EndStripThenBumpOnTheWayRight(FloorMotion& motion,
                                     std::initializer_list<Seen> seen) {
    EndStripThenNextToTheRight(motion, seen);
    RunMoves(motion, 2);
    robot_.stop_after = 10.0;
    robot_.stop_once = true;
  }
  // A strip entered from the side by a next-strip move to the right (facing -v) at
  // its cell's centre, three cells to drive along +u, the cell along -u held blocked:
  // its start is queued, the turn to face that cell runs, the controller senses
  // `seen` there and the rest runs.
  void EnterStripFromTheSideFacingBack(FloorMotion& motion, const Seen& seen) {
    belief_.SetState({-1, 0}, CellState::kObstacle);
    c_.pose = c_.planned = {{0, 0}, 3};
    robot_.pose.theta = -std::numbers::pi / 2;
    Script({{}, seen});
    motion.QueueStripStart(c_, 3, 0, /*after_travel=*/false);
    RunMoves(motion, 1);
    host_.Sense(robot_);
    RunQueue(motion);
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

// A face square across the strip: both forward sensors at 60 mm, both diagonal ones
// alike.
constexpr Seen kSquareFace{
    .diag_left = 66.0, .ahead_left = 60.0, .ahead_right = 60.0, .diag_right = 66.0};
// A face at an angle: the right diagonal sensor sees it far nearer than the left.
constexpr Seen kFaceAtAnAngle{
    .diag_left = 90.0, .ahead_left = 60.0, .ahead_right = 58.0, .diag_right = 45.0};

}  // namespace topocover::floor_motion_test
