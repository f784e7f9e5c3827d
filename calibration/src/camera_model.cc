#include "topocover/calibration/camera_model.h"

#include <cmath>

namespace topocover {

Status CheckImageSize(const CameraIntrinsics& c, int cols, int rows,
                      const std::string& what, const std::string& source) {
  if (c.width <= 0 || (cols == c.width && rows == c.height)) return OkStatus();
  return Error{"the " + what + " is " + std::to_string(cols) + " x " +
                   std::to_string(rows) + " but the camera is " +
                   std::to_string(c.width) + " x " + std::to_string(c.height),
               source};
}

Status CheckIntrinsics(const CameraIntrinsics& c, const std::string& source) {
  auto fail = [&](const std::string& why) { return Status(Error{why, source}); };
  if (c.width < 1 || c.width > 65536 || c.height < 1 || c.height > 65536) {
    return fail("image_width and image_height must be 1 to 65536 pixels (found " +
                std::to_string(c.width) + " x " + std::to_string(c.height) + ")");
  }
  for (double v : {c.fx, c.fy, c.cx, c.cy}) {
    if (!std::isfinite(v)) return fail("camera_matrix has a value that is not finite");
  }
  if (!(c.fx >= 1 && c.fx <= 1e6 && c.fy >= 1 && c.fy <= 1e6))
    return fail("camera_matrix: the focal lengths must be 1 to 1e6 pixels");
  if (!(c.cx >= -c.width && c.cx <= 2.0 * c.width && c.cy >= -c.height &&
        c.cy <= 2.0 * c.height)) {
    return fail(
        "camera_matrix: the principal point must lie within the image or at most "
        "one image size beyond it");
  }
  for (double k : c.distortion) {
    if (!std::isfinite(k) || std::abs(k) > 1e4)
      return fail("distortion_coefficients must be finite, at most 1e4");
  }
  return OkStatus();
}

Point2d Project(const CameraIntrinsics& c, const Point3d& p) {
  Point2d out;
  DistortAndProject(c.fx, c.fy, c.cx, c.cy, c.distortion.data(), p.x / p.z, p.y / p.z,
                    &out.x, &out.y);
  return out;
}

Point2d Undistort(const CameraIntrinsics& c, const Point2d& pixel) {
  const double xd = (pixel.x - c.cx) / c.fx, yd = (pixel.y - c.cy) / c.fy;
  const double* d = c.distortion.data();
  // Fixed-point iteration x = (xd - tangential(x)) / radial(x), then Newton polish
  // on the forward model so that strong barrel distortion converges too.
  double x = xd, y = yd;
  for (int it = 0; it < 20; ++it) {
    const double r2 = x * x + y * y;
    const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
    const double dx = 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
    const double dy = d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
  for (int it = 0; it < 10; ++it) {
    double u, v;
    DistortAndProject(1.0, 1.0, 0.0, 0.0, d, x, y, &u, &v);
    const double ex = u - xd, ey = v - yd;
    if (std::hypot(ex, ey) < 1e-14) break;
    // Numerical Jacobian of the distortion at (x, y).
    const double h = 1e-7;
    double ux, vx, uy, vy;
    DistortAndProject(1.0, 1.0, 0.0, 0.0, d, x + h, y, &ux, &vx);
    DistortAndProject(1.0, 1.0, 0.0, 0.0, d, x, y + h, &uy, &vy);
    const double a = (ux - u) / h, b = (uy - u) / h, cc = (vx - v) / h, dd = (vy - v) / h;
    const double det = a * dd - b * cc;
    if (std::abs(det) < 1e-12) break;
    x -= (dd * ex - b * ey) / det;
    y -= (-cc * ex + a * ey) / det;
  }
  return {x, y};
}

}  // namespace topocover
