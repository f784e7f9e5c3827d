#include "topocover/calibration/intrinsics.h"

#include "topocover/calibration/camera_yaml.h"

#include "reprojection_cost.h"
#include <ceres/ceres.h>
#include <fmt/core.h>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

namespace topocover {

bool IntrinsicsOptions::IsValid(std::string* error) const {
  if (!(robust_loss_px >= 0)) {
    if (error) *error = "robust loss scale must be >= 0 pixels";
    return false;
  }
  if (max_iterations < 1) {
    if (error) *error = "max iterations must be at least 1";
    return false;
  }
  if (!(outlier_factor > 1)) {
    if (error) *error = "outlier factor must be above 1";
    return false;
  }
  return true;
}

std::string IntrinsicsSummary::BriefReport() const {
  return fmt::format(
      "fx {:.3f} fy {:.3f} cx {:.3f} cy {:.3f} k1 {:.5f} k2 {:.5f} p1 {:.6f} p2 {:.6f} "
      "k3 {:.5f}; "
      "RMS {:.4f} px over {} views, {} iterations{}",
      camera.fx, camera.fy, camera.cx, camera.cy, camera.distortion[0],
      camera.distortion[1], camera.distortion[2], camera.distortion[3],
      camera.distortion[4], rms_px, per_view_rms_px.size(), iterations,
      converged ? "" : " (not converged)");
}

nlohmann::json IntrinsicsSummary::ToJson(const std::vector<ChessboardView>& views) const {
  nlohmann::json j;
  nlohmann::json images = nlohmann::json::array(), outliers = nlohmann::json::array();
  for (const ChessboardView& v : views) images.push_back(v.source);
  for (int k : outlier_views) outliers.push_back(views[k].source);
  j["views_used"] = views.size();
  j["images"] = std::move(images);
  j["rms_px"] = rms_px;
  j["per_view_rms_px"] = per_view_rms_px;
  j["outlier_views"] = std::move(outliers);
  j["fx"] = camera.fx;
  j["fy"] = camera.fy;
  j["cx"] = camera.cx;
  j["cy"] = camera.cy;
  j["distortion"] = camera.distortion;
  j["image_width"] = camera.width;
  j["image_height"] = camera.height;
  j["sigma"] = {{"fx", sigma[0]}, {"fy", sigma[1]}, {"cx", sigma[2]},
                {"cy", sigma[3]}, {"k1", sigma[4]}, {"k2", sigma[5]},
                {"p1", sigma[6]}, {"p2", sigma[7]}, {"k3", sigma[8]}};
  j["iterations"] = iterations;
  j["converged"] = converged;
  return j;
}

std::string IntrinsicsSummary::FullReport(
    const std::vector<ChessboardView>& views) const {
  const CameraIntrinsics& c = camera;
  std::string out = fmt::format("  fx {:10.3f} +- {:.3f}   fy {:10.3f} +- {:.3f}\n", c.fx,
                                sigma[0], c.fy, sigma[1]);
  out += fmt::format("  cx {:10.3f} +- {:.3f}   cy {:10.3f} +- {:.3f}\n", c.cx, sigma[2],
                     c.cy, sigma[3]);
  out += fmt::format("  k1 {:.5f}  k2 {:.5f}  p1 {:.6f}  p2 {:.6f}  k3 {:.5f}\n",
                     c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3],
                     c.distortion[4]);
  out += fmt::format("  RMS reprojection error {:.4f} px\n", rms_px);
  for (std::size_t k = 0; k < views.size() && k < per_view_rms_px.size(); ++k) {
    const bool outlier = std::find(outlier_views.begin(), outlier_views.end(),
                                   static_cast<int>(k)) != outlier_views.end();
    out += fmt::format("    {:<40} {:.4f} px{}\n", views[k].source, per_view_rms_px[k],
                       outlier ? "  OUTLIER" : "");
  }
  return out;
}

Status WriteIntrinsicsYaml(const std::string& path, const IntrinsicsSummary& s) {
  CameraYamlExtras extras;
  extras.avg_reprojection_error = s.rms_px;
  extras.per_view_reprojection_errors = s.per_view_rms_px;
  extras.sigma.assign(s.sigma.begin(), s.sigma.end());
  return WriteCameraYaml(path, s.camera, extras);
}

Result<IntrinsicsSummary> CalibrateIntrinsics(const std::vector<ChessboardView>& views,
                                              const BoardSpec& board,
                                              const IntrinsicsOptions& options) {
  std::string why;
  if (!options.IsValid(&why) || !board.IsValid(&why))
    return Error{why, "calibration options"};
  if (views.size() < 3) {
    return Error{
        "need at least 3 views with the board, got " + std::to_string(views.size()), ""};
  }
  const int width = views[0].width, height = views[0].height;
  const std::vector<Point3d> board_points = BoardPoints(board);
  for (const ChessboardView& v : views) {
    if (v.width != width || v.height != height) {
      return Error{"views differ in size (" + std::to_string(v.width) + " x " +
                       std::to_string(v.height) + " against " + std::to_string(width) +
                       " x " + std::to_string(height) + ")",
                   v.source};
    }
    if (v.corners.size() != board_points.size())
      return Error{"wrong number of corners", v.source};
  }

  // Initial estimate: OpenCV's initialisation, then a pose per view.
  std::vector<std::vector<cv::Point3f>> object(views.size());
  std::vector<std::vector<cv::Point2f>> image(views.size());
  for (std::size_t k = 0; k < views.size(); ++k) {
    for (const Point3d& p : board_points) object[k].emplace_back(p.x, p.y, p.z);
    for (const Point2d& p : views[k].corners) image[k].emplace_back(p.x, p.y);
  }
  // OpenCV's initialisation asserts on degenerate views (all corners on a line, a
  // board seen edge on): an error, not an abort.
  cv::Mat k0;
  try {
    k0 = cv::initCameraMatrix2D(object, image, cv::Size(width, height),
                                options.fix_aspect_ratio ? 1.0 : 0.0);
  } catch (const cv::Exception& e) {
    return Error{std::string("the views cannot start a calibration (degenerate "
                             "corners): ") +
                     e.what(),
                 views.front().source};
  }
  double focal[2] = {k0.at<double>(0, 0), k0.at<double>(1, 1)};
  if (options.fix_aspect_ratio) focal[1] = focal[0];
  double pp[2] = {k0.at<double>(0, 2), k0.at<double>(1, 2)};
  if (options.fix_principal_point) {
    pp[0] = (width - 1) / 2.0;
    pp[1] = (height - 1) / 2.0;
  }
  double dist[5] = {0, 0, 0, 0, 0};
  std::vector<std::array<double, 4>> quats(views.size());
  std::vector<std::array<double, 3>> trans(views.size());
  for (std::size_t k = 0; k < views.size(); ++k) {
    cv::Mat rvec, tvec;
    const cv::Mat km =
        (cv::Mat_<double>(3, 3) << focal[0], 0, pp[0], 0, focal[1], pp[1], 0, 0, 1);
    bool posed = false;
    try {
      posed = cv::solvePnP(object[k], image[k], km, cv::noArray(), rvec, tvec);
    } catch (const cv::Exception&) {
      posed = false;
    }
    if (!posed) return Error{"cannot estimate the board's pose", views[k].source};
    const double aa[3] = {rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2)};
    ceres::AngleAxisToQuaternion(aa, quats[k].data());
    trans[k] = {tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)};
  }

  ceres::Problem problem;
  const int focals = options.fix_aspect_ratio ? 1 : 2;
  for (std::size_t k = 0; k < views.size(); ++k) {
    for (std::size_t i = 0; i < board_points.size(); ++i) {
      ceres::CostFunction* cost;
      if (focals == 1) {
        cost = new ceres::AutoDiffCostFunction<BoardReprojection<1>, 2, 1, 2, 5, 4, 3>(
            new BoardReprojection<1>(board_points[i], views[k].corners[i]));
      } else {
        cost = new ceres::AutoDiffCostFunction<BoardReprojection<2>, 2, 2, 2, 5, 4, 3>(
            new BoardReprojection<2>(board_points[i], views[k].corners[i]));
      }
      ceres::LossFunction* loss = options.robust_loss_px > 0
                                      ? new ceres::HuberLoss(options.robust_loss_px)
                                      : nullptr;
      problem.AddResidualBlock(cost, loss, focal, pp, dist, quats[k].data(),
                               trans[k].data());
    }
    problem.SetManifold(quats[k].data(), new ceres::QuaternionManifold);
  }
  if (options.fix_principal_point) problem.SetParameterBlockConstant(pp);
  std::vector<int> fixed;
  fixed.reserve(3);
  if (options.zero_tangential) {
    fixed.push_back(2);
    fixed.push_back(3);
  }
  if (options.fix_k3) fixed.push_back(4);
  if (!fixed.empty()) problem.SetManifold(dist, new ceres::SubsetManifold(5, fixed));

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_SCHUR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-14;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-14;
  solver.num_threads = 1;
  ceres::Solver::Summary result;
  ceres::Solve(solver, &problem, &result);
  if (!result.IsSolutionUsable())
    return Error{"the solver failed: " + result.message, "ceres"};

  IntrinsicsSummary s;
  s.camera.fx = focal[0];
  s.camera.fy = focal[focals - 1];
  s.camera.cx = pp[0];
  s.camera.cy = pp[1];
  std::copy(dist, dist + 5, s.camera.distortion.begin());
  s.camera.width = width;
  s.camera.height = height;
  s.iterations = static_cast<int>(result.iterations.size());
  s.converged = result.termination_type == ceres::CONVERGENCE;

  // Errors per view, with OpenCV's definitions.
  double total = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < views.size(); ++k) {
    double sum = 0;
    for (std::size_t i = 0; i < board_points.size(); ++i) {
      double r[2];
      if (focals == 1) {
        BoardReprojection<1>(board_points[i], views[k].corners[i])(
            focal, pp, dist, quats[k].data(), trans[k].data(), r);
      } else {
        BoardReprojection<2>(board_points[i], views[k].corners[i])(
            focal, pp, dist, quats[k].data(), trans[k].data(), r);
      }
      sum += r[0] * r[0] + r[1] * r[1];
    }
    s.per_view_rms_px.push_back(std::sqrt(sum / board_points.size()));
    total += sum;
    n += board_points.size();
  }
  s.rms_px = std::sqrt(total / static_cast<double>(n));
  std::vector<double> sorted = s.per_view_rms_px;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t k = 0; k < views.size(); ++k) {
    if (s.per_view_rms_px[k] > options.outlier_factor * median)
      s.outlier_views.push_back(static_cast<int>(k));
  }

  // Standard deviations: Ceres's covariance of the intrinsic blocks, scaled by the
  // residual variance (sum of squares over the degrees of freedom).
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.null_space_rank = -1;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{focal, focal},
                                                                 {dist, dist}};
  if (!options.fix_principal_point) blocks.push_back({pp, pp});
  if (covariance.Compute(blocks, &problem)) {
    const int params = focals + (options.fix_principal_point ? 0 : 2) + 5 -
                       static_cast<int>(fixed.size()) +
                       6 * static_cast<int>(views.size());
    const double dof = std::max(1.0, 2.0 * static_cast<double>(n) - params);
    const double variance = total / dof;
    double cf[4], cd[25], cp[4];
    covariance.GetCovarianceBlock(focal, focal, cf);
    covariance.GetCovarianceBlock(dist, dist, cd);
    s.sigma[0] = std::sqrt(cf[0] * variance);
    s.sigma[1] = std::sqrt(cf[focals == 2 ? 3 : 0] * variance);
    if (!options.fix_principal_point) {
      covariance.GetCovarianceBlock(pp, pp, cp);
      s.sigma[2] = std::sqrt(cp[0] * variance);
      s.sigma[3] = std::sqrt(cp[3] * variance);
    }
    for (int i = 0; i < 5; ++i)
      s.sigma[4 + i] = std::sqrt(std::max(0.0, cd[i * 5 + i]) * variance);
  }
  return s;
}

}  // namespace topocover
