// The robot interface: everything a controller knows of the world comes through
// here. The grid simulator and the Khepera driver implement it; the controller
// never includes either. Lengths are in the robot's own length unit (cells on the
// grid, millimetres on a Khepera), angles in radians counter-clockwise, and poses
// in the robot's start frame (x forward at the start, y to its left).
#pragma once

#include "topocover/core/geometry.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace topocover {

// Where one range sensor looks. Its field is the sector of bearings
// [bearing - half_width, bearing + half_width) relative to the robot's heading.
struct RangeSensorSpec {
  double bearing_rad = 0.0;
  double half_width_rad = 0.0;
  // The farthest distance it reports, from the robot's centre, in length units.
  double max_range = 0.0;
  // Where it sits across the heading, + to the left of the centre, in length
  // units: tells apart sensors that look the same way (a Khepera's two forward
  // ones).
  double offset_left = 0.0;
};

struct RobotDescription {
  // "cell" or "mm": the unit of every length crossing this interface.
  std::string length_unit = "cell";
  // Body diameter in length units (1 cell on the grid, 55 mm on a Khepera).
  double body_diameter = 1.0;
  std::vector<RangeSensorSpec> sensors;
  // Whether TurnBy turns by any angle (a Khepera, a robot on a continuous floor);
  // false: by the nearest multiple of 90 degrees (the grid).
  bool turns_any_angle = false;
};

struct RangeReading {
  // Distance from the robot's centre to the nearest obstacle in the sensor's field,
  // in length units; nullopt when nothing is within max_range.
  std::optional<double> distance;
};

struct MotionOutcome {
  // How far the robot actually went (length units) or turned (radians).
  double achieved = 0.0;
  // True when the motion was stopped by contact (a bump) before completion.
  bool bumped = false;
};

class Robot {
 public:
  virtual ~Robot() = default;

  virtual const RobotDescription& Description() const = 0;

  // One reading per sensor of Description().sensors, in the same order. `readings`
  // is resized as needed; passing the same vector again avoids allocation.
  virtual void Sense(std::vector<RangeReading>* readings) = 0;

  // Dead-reckoned pose in the start frame.
  virtual Pose2d Odometry() const = 0;

  // Moves forward by `distance` length units (> 0) along the heading.
  virtual MotionOutcome Forward(double distance) = 0;
  // Moves forward by `distance` along the heading, as Forward does, following a
  // wall on one side with the side range sensors: `side` +1 = the wall is on the
  // left, -1 = on the right. The robot steers sideways to end `max_shift` towards
  // the wall from where the move began (negative: away from it), or nearer, where
  // its body is `gap` from the wall, and keeps that; it ends the move facing its
  // start heading; `achieved` is the distance along the start heading. Robots that
  // cannot steer by their side sensors (the grid simulator: walls fill whole cells)
  // drive straight.
  virtual MotionOutcome FollowWall(double distance, int side, double gap,
                                   double max_shift) {
    static_cast<void>(side);
    static_cast<void>(gap);
    static_cast<void>(max_shift);
    return Forward(distance);
  }
  // Moves straight on towards the surface ahead until the body is `gap` from it,
  // by at most `distance`: a robot that can measure the last millimetres itself
  // (a Khepera: its forward sensors resolve distance to about 10 mm, odometry the
  // rest) goes nearer than its contact stop lets a Forward go. Robots that cannot
  // move Forward(distance).
  virtual MotionOutcome CloseIn(double distance, double gap) {
    static_cast<void>(gap);
    return Forward(distance);
  }
  // Turns in place by 90 degrees.
  virtual MotionOutcome TurnLeft() = 0;
  virtual MotionOutcome TurnRight() = 0;
  // Turns in place by `radians` (+ counter-clockwise), taken in [-pi, pi] (a turn by
  // more than half a turn ends where the shorter one the other way does);
  // `achieved` is the angle turned, signed, as the odometry measures it. Robots
  // that turn only by quarter turns (Description().turns_any_angle false) turn by
  // the nearest multiple of 90 degrees.
  virtual MotionOutcome TurnBy(double radians) {
    const double half = std::numbers::pi / 2;
    const long quarters =
        std::lround(std::remainder(radians, 2 * std::numbers::pi) / half);
    MotionOutcome out;
    for (long k = 0; k < std::abs(quarters); ++k) {
      const double before = Odometry().theta;
      const MotionOutcome turned = quarters > 0 ? TurnLeft() : TurnRight();
      out.achieved += std::remainder(Odometry().theta - before, 2 * std::numbers::pi);
      out.bumped = out.bumped || turned.bumped;
    }
    return out;
  }

  // Whether the last motion command ended in a bump.
  virtual bool LastMoveBumped() const = 0;
};

}  // namespace topocover
