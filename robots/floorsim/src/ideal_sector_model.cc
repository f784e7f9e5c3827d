#include "topocover/floorsim/ideal_sector_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace topocover::floorsim {
namespace {

// Whether the direction (x, y) lies in the sector [bearing - half, bearing + half).
bool InSector(double x, double y, double bearing, double half) {
  const double off = WrapAngle(std::atan2(y, x) - bearing);
  return off >= -half - 1e-12 && off < half;
}

// The distance along the ray from the origin at `angle` to the segment a-b (both
// relative to the origin); +infinity when it misses.
double RayToSegment(double angle, const Point2d& a, const Point2d& b) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double den = dx * ey - dy * ex;
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = (a.x * ey - a.y * ex) / den;
  const double u = (a.x * dy - a.y * dx) / den;
  return t >= 0 && u >= 0 && u <= 1 ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

bool IdealSectorOptions::IsValid(std::string* error) const {
  if (!(range_mm > 0 && range_mm <= 20000)) {
    if (error) *error = "grid: the range must be in (0, 20000] mm";
    return false;
  }
  return true;
}

IdealSectorModel::IdealSectorModel(const IdealSectorOptions& o) : options_(o) {
  for (int k = 0; k < 8; ++k)
    specs_.push_back(
        {WrapAngle(DegToRad(45.0 * k + 22.5)), DegToRad(22.5), o.range_mm, 0.0});
}

void IdealSectorModel::Read(const FloorWorld& world, const Pose2d& pose, std::mt19937_64&,
                            std::vector<RangeReading>* readings) const {
  readings->resize(specs_.size());
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const double bearing = pose.theta + specs_[k].bearing_rad;
    const double half = specs_[k].half_width_rad;
    // The nearest point of a surface within a wedge is its nearest point overall if
    // that lies in the wedge, else an end inside the wedge, else where a side of the
    // wedge crosses it.
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : world.walls) {
      const Point2d a{s.a.x - pose.x, s.a.y - pose.y}, b{s.b.x - pose.x, s.b.y - pose.y};
      const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
      const double t = len2 > 0 ? std::clamp(-(a.x * ex + a.y * ey) / len2, 0.0, 1.0) : 0;
      const Point2d foot{a.x + t * ex, a.y + t * ey};
      if (InSector(foot.x, foot.y, bearing, half)) {
        best = std::min(best, std::hypot(foot.x, foot.y));
        continue;
      }
      for (const Point2d& e : {a, b}) {
        if (InSector(e.x, e.y, bearing, half))
          best = std::min(best, std::hypot(e.x, e.y));
      }
      best = std::min(
          {best, RayToSegment(bearing - half, a, b), RayToSegment(bearing + half, a, b)});
    }
    for (const Disc& d : world.discs) {
      const double cx = d.centre.x - pose.x, cy = d.centre.y - pose.y;
      const double dist = std::hypot(cx, cy);
      if (InSector(cx, cy, bearing, half)) {
        best = std::min(best, std::max(0.0, dist - d.radius));
        continue;
      }
      for (double side : {bearing - half, bearing + half}) {
        const double dx = std::cos(side), dy = std::sin(side);
        const double bb = cx * dx + cy * dy;
        const double q = bb * bb - (dist * dist - d.radius * d.radius);
        if (q >= 0 && bb - std::sqrt(q) >= 0) best = std::min(best, bb - std::sqrt(q));
      }
    }
    if (best <= options_.range_mm)
      (*readings)[k].distance = best;
    else
      (*readings)[k].distance.reset();
  }
}

}  // namespace topocover::floorsim
