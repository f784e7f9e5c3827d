// A robot on the continuous floor: a disc that drives along its heading and turns in
// place, stops on contact with a surface, dead-reckons with optional noise, and
// carries any range sensor model. It implements the robot interface in millimetres,
// so the topological controller runs on it as on a Khepera, with any sensor type.
#pragma once

#include "topocover/controller/robot.h"
#include "topocover/floorsim/floor_world.h"
#include "topocover/floorsim/range_sensor_model.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace topocover::floorsim {

struct FloorRobotOptions {
  double body_diameter_mm = 55.0;  // a Khepera's
  // Motion is integrated in steps of at most this, checking contact at each.
  double step_mm = 1.0;
  // Dead reckoning: each move's length read with relative error N(0,
  // distance_noise), its heading drifting by N(0, heading_noise_deg_per_m) degrees a
  // metre, each turn off by N(0, turn_noise_deg) degrees (the odometry believes it
  // exact). All 0: the odometry is the truth in the start frame.
  double distance_noise = 0.0;
  double heading_noise_deg_per_m = 0.0;
  double turn_noise_deg = 0.0;
  // FollowWall: the sideways drift allowed per mm along, as a heading (degrees).
  double follow_max_angle_deg = 25.0;
  std::uint64_t seed = 1;
  bool IsValid(std::string* error) const;
};

// Where the body has been: floor mm, radians, in order (for the coverage metrics).
struct FloorTrace {
  std::vector<Pose2d> poses;
};

class FloorRobot final : public Robot {
 public:
  // `world` must outlive the robot. `start` in floor mm, radians.
  FloorRobot(const FloorWorld& world, Pose2d start,
             std::unique_ptr<RangeSensorModel> sensors,
             const FloorRobotOptions& options = {});

  const RobotDescription& Description() const override { return description_; }
  void Sense(std::vector<RangeReading>* readings) override;
  Pose2d Odometry() const override { return odometry_; }
  MotionOutcome Forward(double distance_mm) override;
  MotionOutcome CloseIn(double distance_mm, double gap_mm) override;
  MotionOutcome FollowWall(double distance_mm, int side, double gap_mm,
                           double max_shift_mm) override;
  // Quarter turns report the angle's size (as the grid does); TurnBy its sign too.
  MotionOutcome TurnLeft() override { return Rotate(std::numbers::pi / 2); }
  MotionOutcome TurnRight() override {
    MotionOutcome out = Rotate(-std::numbers::pi / 2);
    out.achieved = -out.achieved;
    return out;
  }
  MotionOutcome TurnBy(double radians) override {
    return Rotate(std::remainder(radians, 2 * std::numbers::pi));
  }
  bool LastMoveBumped() const override { return last_bumped_; }

  // Ground truth, for the simulator's records (never for a controller).
  const Pose2d& pose() const { return pose_; }
  const FloorTrace& trace() const { return trace_; }
  long long contacts() const { return contacts_; }
  // Of them, those of CloseIn and FollowWall moves (the rest: Forward's).
  long long close_in_contacts() const { return close_in_contacts_; }
  long long follow_contacts() const { return follow_contacts_; }
  double path_mm() const { return path_mm_; }
  long long senses() const { return senses_; }

 private:
  // Moves the body by `along` on its heading and `across` to its left (one step,
  // no contact check); the odometry follows with its noise.
  void Step(double along, double across);
  // Turns by `angle` (radians, + counter-clockwise); the truth by that and the turn
  // noise, scaled by the angle's share of a quarter turn.
  MotionOutcome Rotate(double angle);
  // The nearest reading of the sensors in `in_field` (nullopt: none saw anything).
  template <typename InField>
  std::optional<double> Nearest(InField in_field);

  const FloorWorld& world_;
  std::unique_ptr<RangeSensorModel> sensors_;
  FloorRobotOptions options_;
  RobotDescription description_;
  Pose2d start_;
  Pose2d pose_;
  Pose2d odometry_;
  std::mt19937_64 rng_;
  FloorTrace trace_;
  std::vector<RangeReading> scratch_;
  bool last_bumped_ = false;
  long long contacts_ = 0;
  long long close_in_contacts_ = 0;
  long long follow_contacts_ = 0;
  long long senses_ = 0;
  double path_mm_ = 0;
};

}  // namespace topocover::floorsim
