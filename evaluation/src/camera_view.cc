#include "topocover/evaluation/camera_view.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace topocover {
namespace {

// Whether the floor point's pixel is in the frame (pixel centres 0 .. size - 1).
bool InFrame(const FloorCalibration& floor, const Point2d& px) {
  return std::isfinite(px.x) && std::isfinite(px.y) && px.x >= 0 && px.y >= 0 &&
         px.x <= floor.camera.width - 1.0 && px.y <= floor.camera.height - 1.0;
}

}  // namespace

FloorRegion CameraView(const FloorCalibration& floor, const CameraViewOptions& o) {
  const Point2d centre_px{0.5 * (floor.camera.width - 1),
                          0.5 * (floor.camera.height - 1)};
  const std::optional<Point2d> centre = ImageToFloor(floor, centre_px);
  if (!centre || !(o.directions >= 8) || !(o.step_mm > 0) || !(o.max_range_mm > 0))
    return FloorRegion();
  std::vector<Point2d> ring;
  ring.reserve(o.directions);
  for (int k = 0; k < o.directions; ++k) {
    const double a = 2 * std::numbers::pi * k / o.directions;
    const Point2d u{std::cos(a), std::sin(a)};
    auto at = [&](double s) { return Point2d{centre->x + s * u.x, centre->y + s * u.y}; };
    // Out along the ray while the pixel stays in the frame and moves away from the
    // centre's pixel (past a fold the lens model no longer describes the camera).
    double inside = 0, outside = -1, last_r = 0;
    for (double s = o.step_mm; s <= o.max_range_mm; s += o.step_mm) {
      const Point2d px = FloorToImage(floor, at(s));
      const double r = Distance(px, centre_px);
      if (!InFrame(floor, px) || r <= last_r) {
        outside = s;
        break;
      }
      inside = s;
      last_r = r;
    }
    if (outside > 0) {
      // Bisection to 0.01 mm between the last step in and the first out.
      double lo = inside, hi = outside;
      double lo_r = Distance(FloorToImage(floor, at(lo)), centre_px);
      while (hi - lo > 0.01) {
        const double mid = 0.5 * (lo + hi);
        const Point2d px = FloorToImage(floor, at(mid));
        const double r = Distance(px, centre_px);
        if (InFrame(floor, px) && r > lo_r) {
          lo = mid;
          lo_r = r;
        } else {
          hi = mid;
        }
      }
      inside = lo;
    }
    ring.push_back(at(inside));
  }
  return FloorRegion::Polygon(ring);
}

}  // namespace topocover
