// FloorMotion, lattice: the map cells laid by a wall beside the start.
#include "topocover/controller/floor_motion.h"

#include "floor_sensing.h"

#include <algorithm>
#include <cmath>

namespace topocover {

void FloorMotion::LayLattice(Robot& robot, MotionContext& c) {
  anchored_ = options_.follow_side_walls && AnchorLattice(robot, c);
}

bool FloorMotion::AnchorLattice(Robot& robot, MotionContext& c) {
  // A wall beside the start, on the side the sweep leaves behind: the strips are
  // laid so that the first one runs `wall_gap` from it (shifted by at most 0.49
  // strip steps, so the robot starts in the cell it stands in; it steps onto the
  // line before its first strip). The strips are then one body apart from the wall
  // on: nothing is left between it and the first.
  const double dx = c.lattice.step();
  const int behind = -c.host->SweepSide();  // +1: the left of the start heading
  robot.Sense(&c.readings);
  const std::optional<double> wall = floor::NearestBeside(c.sensors, c.readings, behind);
  if (!wall) return false;
  const double shift =
      std::min(floor::RoomBefore(c.body, *wall, options_.wall_gap), 0.49 * dx);
  if (!(shift > 0.02 * dx)) return false;
  const Pose2d at = robot.Odometry();
  Point2d origin{at.x - behind * shift * std::sin(at.theta),
                 at.y + behind * shift * std::cos(at.theta)};
  origin.x = std::remainder(origin.x, dx);
  origin.y = std::remainder(origin.y, dx);
  c.lattice.set_origin(origin);
  return true;
}

}  // namespace topocover
