// Intrinsic calibration from chessboard views, refined with Ceres Solver: pinhole
// fx, fy, cx, cy and Brown-Conrady k1, k2, p1, p2, k3, one pose per view (a unit
// quaternion on Ceres's QuaternionManifold, and a translation), automatic
// differentiation, an optional robust loss. Initial estimate from OpenCV's
// initialisation (cv::initCameraMatrix2D, then cv::solvePnP per view).
#pragma once

#include "topocover/calibration/camera_model.h"
#include "topocover/calibration/chessboard.h"
#include "topocover/core/error.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace topocover {

struct IntrinsicsOptions {
  // Keep fx = fy (OpenCV's CALIB_FIX_ASPECT_RATIO with a unit ratio).
  bool fix_aspect_ratio = false;
  // Keep the principal point at the image centre.
  bool fix_principal_point = false;
  // Keep p1 = p2 = 0.
  bool zero_tangential = false;
  // Keep k3 = 0.
  bool fix_k3 = false;
  // Huber loss scale in pixels; 0 = plain least squares (what OpenCV minimises).
  double robust_loss_px = 0.0;
  int max_iterations = 200;
  // A view whose RMS exceeds this multiple of the median view RMS is an outlier
  // (with the same noise everywhere, views' RMS agree within tens of percent).
  double outlier_factor = 3.0;

  bool IsValid(std::string* error) const;
};

struct IntrinsicsSummary {
  CameraIntrinsics camera;
  // OpenCV's definition: sqrt(sum of squared point errors / number of points).
  double rms_px = 0.0;
  std::vector<double> per_view_rms_px;
  std::vector<int> outlier_views;  // indices into the views given
  // Standard deviations of fx, fy, cx, cy, k1, k2, p1, p2, k3 from Ceres's
  // covariance scaled by the residual variance (0 for fixed parameters).
  std::array<double, 9> sigma{};
  int iterations = 0;
  bool converged = false;

  std::string BriefReport() const;
  // The summary with each view named by its image (`views` as calibrated):
  // views_used, images, rms_px, per_view_rms_px, outlier_views, the intrinsics, sigma,
  // iterations, converged.
  nlohmann::json ToJson(const std::vector<ChessboardView>& views) const;
  // The intrinsics with their sigmas and each view's error, a line each.
  std::string FullReport(const std::vector<ChessboardView>& views) const;
};

// camera.yml (OpenCV's layout) with the fit's errors and sigmas beside the camera.
Status WriteIntrinsicsYaml(const std::string& path, const IntrinsicsSummary& summary);

// Needs at least 3 views of the same image size.
Result<IntrinsicsSummary> CalibrateIntrinsics(const std::vector<ChessboardView>& views,
                                              const BoardSpec& board,
                                              const IntrinsicsOptions& options = {});

}  // namespace topocover
