// Ceres cost functors of the calibrations (private; tests may include). Residuals
// are pixel errors of a board or floor point seen through the camera.
#pragma once

#include "topocover/calibration/camera_model.h"

#include <ceres/rotation.h>

namespace topocover {

// Residual of one board corner: focal (fx, fy) or a single focal when the aspect is
// fixed, principal point (cx, cy), distortion (5), pose q (w, x, y, z), t (3).
template <int kFocals>
struct BoardReprojection {
  BoardReprojection(const Point3d& point, const Point2d& observed)
      : point_(point), observed_(observed) {}

  template <typename T>
  bool operator()(const T* focal, const T* pp, const T* dist, const T* q, const T* t,
                  T* residual) const {
    const T p[3] = {T(point_.x), T(point_.y), T(point_.z)};
    T c[3];
    ceres::UnitQuaternionRotatePoint(q, p, c);
    c[0] += t[0];
    c[1] += t[1];
    c[2] += t[2];
    T u, v;
    const T& fy = kFocals == 2 ? focal[kFocals - 1] : focal[0];
    DistortAndProject(focal[0], fy, pp[0], pp[1], dist, c[0] / c[2], c[1] / c[2], &u, &v);
    residual[0] = u - T(observed_.x);
    residual[1] = v - T(observed_.y);
    return true;
  }

  Point3d point_;
  Point2d observed_;
};

}  // namespace topocover
