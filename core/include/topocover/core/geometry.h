// Plain geometric value types shared by every module. The frame and unit of a
// value are in the variable's name at the point of use (`robot_in_start`,
// `point_in_floor_mm`), not in the type.
#pragma once

#include <cmath>
#include <numbers>

namespace topocover {

struct Point2d {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2d&, const Point2d&) = default;
};

// A planar pose: position and heading theta in radians, counter-clockwise from +x.
struct Pose2d {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  friend bool operator==(const Pose2d&, const Pose2d&) = default;
};

// An integer grid cell: cell (i, j) spans [i, i+1) x [j, j+1) in cell units, x east,
// y north, origin at the grid's south-west corner.
struct CellIndex {
  int i = 0;
  int j = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
  friend auto operator<=>(const CellIndex&, const CellIndex&) = default;
};

// Points taken as vectors: a + k b, and the dot product.
inline Point2d Add(const Point2d& a, const Point2d& b, double k = 1.0) {
  return {a.x + k * b.x, a.y + k * b.y};
}
inline double Dot(const Point2d& a, const Point2d& b) { return a.x * b.x + a.y * b.y; }

inline double Distance(const Point2d& a, const Point2d& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double angle_rad) {
  angle_rad = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  if (angle_rad <= -std::numbers::pi) angle_rad += 2.0 * std::numbers::pi;
  return angle_rad;
}

// A point given in the frame of `frame` (its origin at frame's position, +x along
// its heading), in the frame `frame` is given in: odometry from a robot's start
// frame onto the floor at its start pose.
inline Point2d FromFrame(const Pose2d& frame, const Point2d& point_in_frame) {
  const double c = std::cos(frame.theta), s = std::sin(frame.theta);
  return {frame.x + c * point_in_frame.x - s * point_in_frame.y,
          frame.y + s * point_in_frame.x + c * point_in_frame.y};
}

inline double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }
inline double RadToDeg(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace topocover
