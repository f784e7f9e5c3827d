// A range sensor type on the continuous floor: the fields it describes to a
// controller (the robot interface's RangeSensorSpec, distances from the robot's
// centre in mm) and the readings it gives at a pose. Laser, sonar, infra-red and the
// grid's ideal sectors implement it (docs/sensors.md gives each model and its
// sources).
#pragma once

#include "topocover/controller/robot.h"
#include "topocover/floorsim/floor_world.h"

#include <random>
#include <string_view>
#include <vector>

namespace topocover::floorsim {

class RangeSensorModel {
 public:
  virtual ~RangeSensorModel() = default;
  virtual std::string_view Name() const = 0;
  // One field per reading Read gives, in the same order.
  virtual const std::vector<RangeSensorSpec>& Specs() const = 0;
  // The readings of a robot at `pose` (floor mm, radians) in `world`, drawing any
  // noise from `rng`; `readings` is resized to Specs().size().
  virtual void Read(const FloorWorld& world, const Pose2d& pose, std::mt19937_64& rng,
                    std::vector<RangeReading>* readings) const = 0;
};

// Where a sensor mounted at `mount` (robot frame: x forward, y left, heading) on a
// robot at `pose` stands, and which way it looks, in the floor frame.
Pose2d MountedPose(const Pose2d& pose, const Pose2d& mount);

}  // namespace topocover::floorsim
