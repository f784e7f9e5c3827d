#include "topocover/floorsim/range_sensor_model.h"

#include <cmath>

namespace topocover::floorsim {

Pose2d MountedPose(const Pose2d& p, const Pose2d& m) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {p.x + c * m.x - s * m.y, p.y + s * m.x + c * m.y, p.theta + m.theta};
}

}  // namespace topocover::floorsim
