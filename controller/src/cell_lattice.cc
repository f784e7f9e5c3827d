#include "topocover/controller/cell_lattice.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace topocover {

MapPose CellLattice::PoseOf(const Pose2d& at) const {
  const long q = std::lround(at.theta / (std::numbers::pi / 2));
  return MapPose{
      {fixed_row ? *fixed_row : static_cast<int>(std::lround((at.x - origin_.x) / step_)),
       fixed_column ? *fixed_column
                    : static_cast<int>(std::lround((at.y - origin_.y) / step_))},
      static_cast<int>(((q % 4) + 4) % 4)};
}

CellLattice::Offsets CellLattice::OffsetsFrom(const Pose2d& at, const MapPose& pose,
                                              int side) const {
  const CellIndex step = DirStep(pose.dir);
  const CellIndex across = DirStep(pose.dir + (side > 0 ? 1 : 3));
  const Point2d next = CentreOf({pose.cell.i + step.i, pose.cell.j + step.j}),
                here = CentreOf(pose.cell);
  return {(next.x - at.x) * step.i + (next.y - at.y) * step.j,
          (at.x - here.x) * across.i + (at.y - here.y) * across.j};
}

double CellLattice::MoveLength(double along) const {
  return std::clamp(along, 0.5 * step_, 1.95 * step_);
}

}  // namespace topocover
