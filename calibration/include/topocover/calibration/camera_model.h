// The pinhole camera with Brown-Conrady distortion, exactly as OpenCV models it
// (cv::projectPoints with 5 coefficients k1, k2, p1, p2, k3), so our parameters and
// OpenCV's mean the same thing. One camera model for calibration, tracking,
// rendering and composites.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"

#include <array>
#include <string>

namespace topocover {

struct CameraIntrinsics {
  double fx = 1.0, fy = 1.0;  // focal lengths, pixels
  double cx = 0.0, cy = 0.0;  // principal point, pixels
  // OpenCV order: k1, k2, p1, p2, k3.
  std::array<double, 5> distortion{0, 0, 0, 0, 0};
  int width = 0, height = 0;  // image size, pixels
};

struct Point3d {
  double x = 0.0, y = 0.0, z = 0.0;
};

// A normalised image point (x/z, y/z) through the distortion, then the intrinsics.
template <typename T>
void DistortAndProject(const T& fx, const T& fy, const T& cx, const T& cy, const T* d,
                       const T& x, const T& y, T* u, T* v) {
  const T r2 = x * x + y * y;
  const T radial = T(1) + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const T xd = x * radial + T(2) * d[2] * x * y + d[3] * (r2 + T(2) * x * x);
  const T yd = y * radial + d[2] * (r2 + T(2) * y * y) + T(2) * d[3] * x * y;
  *u = fx * xd + cx;
  *v = fy * yd + cy;
}

// OK when an image of `cols` x `rows` is the camera's size (or the camera's size is
// unknown, 0); otherwise an Error "the <what> is W x H but the camera is W x H"
// naming `source`.
Status CheckImageSize(const CameraIntrinsics& camera, int cols, int rows,
                      const std::string& what, const std::string& source);

// OK when the intrinsics can be a camera's: every value finite, focal lengths from
// 1 to 10^6 pixels, the image 1 to 65,536 pixels each way, the principal point within
// the image or at most one image size beyond it, distortion coefficients at most
// 10^4; otherwise an Error naming the key (camera_matrix, image_width, ...) and
// `source`.
Status CheckIntrinsics(const CameraIntrinsics& camera, const std::string& source);

// Pixel of a point in the camera frame (z > 0 in front of the camera).
Point2d Project(const CameraIntrinsics& camera, const Point3d& point_in_camera);

// The normalised, undistorted image point (x/z, y/z) of a pixel: inverts the
// distortion iteratively (as cv::undistortPoints does, with more iterations).
Point2d Undistort(const CameraIntrinsics& camera, const Point2d& pixel);

}  // namespace topocover
