// The map cells laid on the floor: a square lattice one strip step across in the
// robot's start frame, and which cell a robot at a given odometry pose counts as
// standing in. On the grid the lattice is the simulator's own; on a continuous
// floor it may be shifted (laid by a wall beside the start), and a robot standing
// off its cell's centre (closed in on a wall, driving a band) may be counted in
// the cell it came from.
#pragma once

#include "topocover/controller/free_space_belief.h"
#include "topocover/core/geometry.h"

#include <optional>

namespace topocover {

class CellLattice {
 public:
  explicit CellLattice(double step = 1.0) : step_(step) {}

  double step() const { return step_; }
  // The lattice point of map cell (0, 0) in the start frame.
  Point2d origin() const { return origin_; }
  void set_origin(Point2d origin) { origin_ = origin; }

  Point2d CentreOf(CellIndex c) const {
    return {origin_.x + c.i * step_, origin_.y + c.j * step_};
  }
  // The cell and the nearest of the four map directions of a robot at `at`, with
  // the fixed row and column (below) in place of the ones odometry gives.
  MapPose PoseOf(const Pose2d& at) const;

  // Where a robot at `at`, counted at `pose`, stands: `along`, how far the next
  // map cell's centre is along the heading; `across`, how far it stands off its
  // cell's centre line towards `side` (+1 left, -1 right).
  struct Offsets {
    double along = 0.0, across = 0.0;
  };
  Offsets OffsetsFrom(const Pose2d& at, const MapPose& pose, int side) const;
  // A move to the next cell's centre `along` away, within what one move may be
  // (up to nearly two steps after closing in on a wall).
  double MoveLength(double along) const;

  // After closing in on a wall at a strip end (up to 0.9 strip steps past the cell
  // centre), the map row (u) the robot counts as standing in until its next move
  // along the strips, and the heading it closed in along.
  std::optional<int> fixed_row;
  int fixed_row_heading = 0;
  // During a band pass or a bypass, the map column (v) the robot counts as standing
  // in, whatever its sideways offset.
  std::optional<int> fixed_column;

 private:
  double step_;
  Point2d origin_;
};

}  // namespace topocover
