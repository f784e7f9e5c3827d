#include "topocover/calibration/floor.h"

#include "topocover/core/csv_table.h"

#include "floor_params.h"
#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <fmt/core.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <pugixml.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

namespace topocover {
namespace {

// Parameters of the planar model: f, cx, cy, k1, k2, rotation (3), translation (3).
constexpr int kPlanarParams = 11;
// Parameters of the pose model: rotation (3), translation (3).
constexpr int kPoseParams = 6;

template <typename T>
void FloorToCamera(const T* r, const T* t, const Point2d& floor_mm, T* c) {
  const T p[3] = {T(floor_mm.x), T(floor_mm.y), T(0)};
  ceres::AngleAxisRotatePoint(r, p, c);
  c[0] += t[0];
  c[1] += t[1];
  c[2] += t[2];
}

struct PlanarCost {
  PlanarCost(const FloorCorrespondence& c) : c_(c) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    T cam[3];
    FloorToCamera(p + 5, p + 8, c_.floor_mm, cam);
    const T d[5] = {p[3], p[4], T(0), T(0), T(0)};
    T u, v;
    DistortAndProject(p[0], p[0], p[1], p[2], d, cam[0] / cam[2], cam[1] / cam[2], &u,
                      &v);
    residual[0] = u - T(c_.pixel.x);
    residual[1] = v - T(c_.pixel.y);
    return true;
  }
  FloorCorrespondence c_;
};

struct PoseCost {
  PoseCost(const FloorCorrespondence& c, const CameraIntrinsics& k) : c_(c), k_(k) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    T cam[3];
    FloorToCamera(p, p + 3, c_.floor_mm, cam);
    T d[5];
    for (int i = 0; i < 5; ++i) d[i] = T(k_.distortion[i]);
    T u, v;
    DistortAndProject(T(k_.fx), T(k_.fy), T(k_.cx), T(k_.cy), d, cam[0] / cam[2],
                      cam[1] / cam[2], &u, &v);
    residual[0] = u - T(c_.pixel.x);
    residual[1] = v - T(c_.pixel.y);
    return true;
  }
  FloorCorrespondence c_;
  CameraIntrinsics k_;
};

Status CheckGeometry(const std::vector<FloorCorrespondence>& points) {
  if (points.size() < 4) {
    return Error{"need at least 4 floor points, got " + std::to_string(points.size()),
                 ""};
  }
  double mx = 0, my = 0;
  for (const auto& p : points) {
    mx += p.floor_mm.x / points.size();
    my += p.floor_mm.y / points.size();
  }
  double sxx = 0, syy = 0, sxy = 0;
  for (const auto& p : points) {
    sxx += (p.floor_mm.x - mx) * (p.floor_mm.x - mx);
    syy += (p.floor_mm.y - my) * (p.floor_mm.y - my);
    sxy += (p.floor_mm.x - mx) * (p.floor_mm.y - my);
  }
  const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
  const double small = tr / 2 - std::sqrt(std::max(0.0, tr * tr / 4 - det));
  if (!(tr > 0) || small / tr < 1e-6) {
    return Error{"the floor points are collinear: a line does not fix a plane", ""};
  }
  return OkStatus();
}

struct Fit {
  std::vector<double> params;
  std::vector<double> covariance;
  double rms_px = 0;
};

// Levenberg-Marquardt from `params`: first with k1 alone (a stable start under strong
// distortion) when `staged`, then every free parameter.
Result<Fit> Refine(const std::vector<FloorCorrespondence>& points, const FloorOptions& o,
                   const CameraIntrinsics& camera, bool covariance,
                   std::vector<double> params, bool staged,
                   const std::function<bool(const double*)>* done = nullptr) {
  Fit fit;
  fit.params = std::move(params);
  ceres::Problem problem;
  if (o.model == FloorModel::kPlanar) {
    for (const auto& p : points) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<PlanarCost, 2, kPlanarParams>(
              new PlanarCost(p)),
          nullptr, fit.params.data());
    }
  } else {
    for (const auto& p : points) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PoseCost, 2, kPoseParams>(
                                   new PoseCost(p, camera)),
                               nullptr, fit.params.data());
    }
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = 200;
  solver.function_tolerance = 1e-14;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-14;
  if (!staged) {
    // From a fit of all but one of these points: the minimum is a small step away;
    // a relative change of the parameters of 1e-10 moves no position by a micron.
    solver.function_tolerance = 1e-12;
    solver.parameter_tolerance = 1e-10;
    solver.gradient_tolerance = 1e-12;
  }
  // Done when what the fit is for has settled (the leave-one-out fits: the left-out
  // point's floor position), whatever the parameters still do along the planar
  // model's valley (focal length against camera distance).
  struct Settled : ceres::IterationCallback {
    const std::function<bool(const double*)>* done;
    const double* params;
    ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
      return (*done)(params) ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                             : ceres::SOLVER_CONTINUE;
    }
  } settled;
  if (done) {
    settled.done = done;
    settled.params = fit.params.data();
    solver.update_state_every_iteration = true;
    solver.callbacks.push_back(&settled);
  }
  ceres::Solver::Summary summary;
  std::vector<int> fixed;
  if (o.model == FloorModel::kPlanar) {
    fixed.reserve(3);
    if (o.fix_principal_point) {
      fixed.push_back(1);
      fixed.push_back(2);
    }
    if (staged) {
      std::vector<int> stage1 = fixed;
      stage1.push_back(4);
      problem.SetManifold(fit.params.data(),
                          new ceres::SubsetManifold(kPlanarParams, stage1));
      ceres::Solve(solver, &problem, &summary);
    }
    if (o.radial_terms == 1) fixed.push_back(4);
    if (fixed.empty()) {
      problem.SetManifold(fit.params.data(), nullptr);
    } else {
      problem.SetManifold(fit.params.data(),
                          new ceres::SubsetManifold(kPlanarParams, fixed));
    }
  }
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable())
    return Error{"the solver failed: " + summary.message, "ceres"};
  const int n = static_cast<int>(points.size());
  fit.rms_px = std::sqrt(2.0 * summary.final_cost / n);
  if (covariance) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    ceres::Covariance cov(co);
    const double* block = fit.params.data();
    const std::vector<std::pair<const double*, const double*>> blocks = {{block, block}};
    if (cov.Compute(blocks, &problem)) {
      const int m = static_cast<int>(fit.params.size());
      fit.covariance.resize(static_cast<std::size_t>(m) * m);
      cov.GetCovarianceBlock(block, block, fit.covariance.data());
      const int free_params = m - static_cast<int>(fixed.size());
      const double variance = 2.0 * summary.final_cost / std::max(1, 2 * n - free_params);
      for (double& c : fit.covariance) c *= variance;
    }
  }
  return fit;
}

// The fit of `points` from OpenCV's estimate.
Result<Fit> Solve(const std::vector<FloorCorrespondence>& points, const FloorOptions& o,
                  const CameraIntrinsics& camera, bool covariance) {
  // Initial estimate: the camera matrix from the plane's homography (planar
  // model) or the given one, then the pose by PnP.
  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> image;
  for (const auto& p : points) {
    object.emplace_back(p.floor_mm.x, p.floor_mm.y, 0.f);
    image.emplace_back(p.pixel.x, p.pixel.y);
  }
  cv::Mat k, d = cv::Mat::zeros(5, 1, CV_64F);
  if (o.model == FloorModel::kPlanar) {
    k = cv::initCameraMatrix2D(std::vector<std::vector<cv::Point3f>>{object},
                               std::vector<std::vector<cv::Point2f>>{image},
                               cv::Size(o.image_width, o.image_height), 1.0);
    k.at<double>(0, 2) = (o.image_width - 1) / 2.0;
    k.at<double>(1, 2) = (o.image_height - 1) / 2.0;
  } else {
    k = (cv::Mat_<double>(3, 3) << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0,
         1);
    for (int i = 0; i < 5; ++i) d.at<double>(i) = camera.distortion[i];
  }
  cv::Mat rvec, tvec;
  try {
    if (!cv::solvePnP(object, image, k, d, rvec, tvec)) {
      return Error{"cannot estimate the camera's pose from the points", ""};
    }
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot estimate the camera's pose: ") + e.what(), ""};
  }
  std::vector<double> params;
  if (o.model == FloorModel::kPlanar) {
    params = {k.at<double>(0, 0),
              k.at<double>(0, 2),
              k.at<double>(1, 2),
              0,
              0,
              rvec.at<double>(0),
              rvec.at<double>(1),
              rvec.at<double>(2),
              tvec.at<double>(0),
              tvec.at<double>(1),
              tvec.at<double>(2)};
  } else {
    params = {rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2),
              tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)};
  }
  return Refine(points, o, camera, covariance, params, true);
}

std::optional<double> ParseNumber(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (...) {
    return std::nullopt;
  }
}

Result<std::vector<FloorCorrespondence>> LoadXml(const std::string& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(path.c_str());
  if (!r) return Error{std::string("not valid XML: ") + r.description(), path};
  std::vector<FloorCorrespondence> out;
  int index = 0;
  for (const pugi::xpath_node& node : doc.select_nodes("//point")) {
    ++index;
    const pugi::xml_node p = node.node();
    double v[4];
    const char* keys[4] = {"xworld", "yworld", "ximage", "yimage"};
    for (int k = 0; k < 4; ++k) {
      const pugi::xml_node child = p.child(keys[k]);
      const std::string text =
          child ? child.text().as_string() : p.attribute(keys[k]).as_string();
      const std::optional<double> x = ParseNumber(text);
      if (!x) {
        return Error{
            "point " + std::to_string(index) + ": missing or bad <" + keys[k] + ">",
            path};
      }
      v[k] = *x;
    }
    out.push_back({{v[0], v[1]}, {v[2], v[3]}});
  }
  if (out.empty())
    return Error{"no <point> elements with xworld, yworld, ximage, yimage", path};
  return out;
}

Result<std::vector<FloorCorrespondence>> LoadCsv(const std::string& path) {
  Result<CsvTable> t = ReadCsvColumns(path, {{"x_mm"}, {"y_mm"}, {"u_px"}, {"v_px"}});
  if (!t) return t.error();
  std::vector<FloorCorrespondence> out;
  for (std::size_t r = 0; r < t->rows.size(); ++r) {
    Result<std::vector<double>> v = t->Numbers(r, 4);
    if (!v) return v.error();
    out.push_back({{(*v)[0], (*v)[1]}, {(*v)[2], (*v)[3]}});
  }
  return out;
}

}  // namespace

namespace floor_params {

FloorCalibration FromParams(FloorModel model, const CameraIntrinsics& camera,
                            const double* p) {
  FloorCalibration f;
  f.model = model;
  f.camera = camera;
  if (model == FloorModel::kPlanar) {
    f.camera.fx = f.camera.fy = p[0];
    f.camera.cx = p[1];
    f.camera.cy = p[2];
    f.camera.distortion = {p[3], p[4], 0, 0, 0};
    f.rotation = {p[5], p[6], p[7]};
    f.translation = {p[8], p[9], p[10]};
  } else {
    f.rotation = {p[0], p[1], p[2]};
    f.translation = {p[3], p[4], p[5]};
  }
  return f;
}

std::vector<double> ToParams(const FloorCalibration& f) {
  if (f.model == FloorModel::kPlanar) {
    return {f.camera.fx,
            f.camera.cx,
            f.camera.cy,
            f.camera.distortion[0],
            f.camera.distortion[1],
            f.rotation[0],
            f.rotation[1],
            f.rotation[2],
            f.translation[0],
            f.translation[1],
            f.translation[2]};
  }
  return {f.rotation[0],    f.rotation[1],    f.rotation[2],
          f.translation[0], f.translation[1], f.translation[2]};
}

}  // namespace floor_params

using floor_params::FromParams;
using floor_params::ToParams;

bool FloorOptions::IsValid(std::string* error) const {
  if (radial_terms < 1 || radial_terms > 2) {
    if (error) *error = "radial terms must be 1 or 2";
    return false;
  }
  if (image_width <= 0 || image_height <= 0 || image_width > 65536 ||
      image_height > 65536) {
    if (error) *error = "the image size must be 1 to 65536 pixels each way";
    return false;
  }
  if (!(max_rms_px > 0)) {
    if (error) *error = "the largest reprojection RMS must be positive";
    return false;
  }
  return true;
}

int FloorFreeParameters(const FloorOptions& o) {
  if (o.model == FloorModel::kPose) return kPoseParams;
  return kPlanarParams - (o.fix_principal_point ? 2 : 0) - (o.radial_terms == 1 ? 1 : 0);
}

Result<std::vector<FloorCorrespondence>> LoadFloorPoints(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{"no such points file", path};
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".xml" ? LoadXml(path) : LoadCsv(path);
}

double CameraSide(const FloorCalibration& f) {
  // The camera's centre in the floor frame is -R^T t: its z is the camera's side.
  const double minus_r[3] = {-f.rotation[0], -f.rotation[1], -f.rotation[2]};
  double rt[3];
  ceres::AngleAxisRotatePoint(minus_r, f.translation.data(), rt);
  return -rt[2] >= 0 ? 1.0 : -1.0;
}

double CameraHeightMm(const FloorCalibration& f) {
  const double minus_r[3] = {-f.rotation[0], -f.rotation[1], -f.rotation[2]};
  double rt[3];
  ceres::AngleAxisRotatePoint(minus_r, f.translation.data(), rt);
  return std::abs(rt[2]);
}

Point2d FloorToImage(const FloorCalibration& f, const Point2d& floor_mm,
                     double height_mm) {
  double c[3];
  const double p[3] = {floor_mm.x, floor_mm.y,
                       height_mm == 0.0 ? 0.0 : CameraSide(f) * height_mm};
  ceres::AngleAxisRotatePoint(f.rotation.data(), p, c);
  for (int k = 0; k < 3; ++k) c[k] += f.translation[k];
  return Project(f.camera, {c[0], c[1], c[2]});
}

std::optional<Point2d> ImageToFloor(const FloorCalibration& f, const Point2d& pixel,
                                    double height_mm) {
  const Point2d n = Undistort(f.camera, pixel);
  // Ray d in the camera frame; floor point X_f = R^T (lambda d - t) with z_f the
  // height on the camera's side.
  const double d[3] = {n.x, n.y, 1.0};
  const double minus_r[3] = {-f.rotation[0], -f.rotation[1], -f.rotation[2]};
  double rd[3], rt[3];
  ceres::AngleAxisRotatePoint(minus_r, d, rd);
  ceres::AngleAxisRotatePoint(minus_r, f.translation.data(), rt);
  if (std::abs(rd[2]) < 1e-12) return std::nullopt;
  const double z = (-rt[2] >= 0 ? 1.0 : -1.0) * height_mm;
  const double lambda = (z + rt[2]) / rd[2];
  if (lambda <= 0) return std::nullopt;
  return Point2d{lambda * rd[0] - rt[0], lambda * rd[1] - rt[1]};
}

Result<FloorSummary> CalibrateFloor(
    const std::vector<FloorCorrespondence>& points, const FloorOptions& options,
    const CameraIntrinsics* camera, bool leave_one_out,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  std::string why;
  if (!options.IsValid(&why)) return Error{why, "floor options"};
  if (Status s = CheckGeometry(points); !s) return s.error();
  const int free_params = FloorFreeParameters(options);
  const std::size_t needed = static_cast<std::size_t>(free_params + 2 + 1) / 2;
  if (points.size() < needed) {
    return Error{fmt::format("{} points fit the {} model's {} parameters exactly, or "
                             "nearly: at least {} are needed for a calibration that "
                             "can be checked",
                             points.size(),
                             options.model == FloorModel::kPlanar ? "planar" : "pose",
                             free_params, needed),
                 ""};
  }
  if (options.model == FloorModel::kPose && !camera) {
    return Error{"the pose model needs the camera's intrinsics", ""};
  }
  CameraIntrinsics base;
  if (camera) base = *camera;
  base.width = camera ? camera->width : options.image_width;
  base.height = camera ? camera->height : options.image_height;
  Result<Fit> fit = Solve(points, options, base, true);
  if (!fit) return fit.error();
  FloorSummary s;
  s.calibration = FromParams(options.model, base, fit->params.data());
  s.calibration.covariance = fit->covariance;
  s.calibration.parameter_names =
      options.model == FloorModel::kPlanar
          ? std::vector<std::string>{"f",  "cx", "cy", "k1", "k2", "r0",
                                     "r1", "r2", "t0", "t1", "t2"}
          : std::vector<std::string>{"r0", "r1", "r2", "t0", "t1", "t2"};
  s.rms_px = fit->rms_px;
  for (const FloorCorrespondence& p : points) {
    const auto back = ImageToFloor(s.calibration, p.pixel);
    const double e =
        back ? Distance(*back, p.floor_mm) : std::numeric_limits<double>::infinity();
    s.error_mm.push_back(e);
    s.mean_error_mm += e / points.size();
    s.max_error_mm = std::max(s.max_error_mm, e);
  }
  if (!(s.rms_px <= options.max_rms_px)) {
    // The point the fit reprojects worst.
    std::size_t worst = 0;
    double worst_px = -1;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Point2d px = FloorToImage(s.calibration, points[k].floor_mm);
      const double e = Distance(px, points[k].pixel);
      if (!(e <= worst_px)) {
        worst_px = e;
        worst = k;
      }
    }
    return Error{fmt::format("the fit's reprojection RMS is {:.1f} px, above {:g} px: "
                             "not a calibration. The worst is point {} (floor {:g}, "
                             "{:g} mm, pixel {:g}, {:g}), {:.1f} px off",
                             s.rms_px, options.max_rms_px, worst + 1,
                             points[worst].floor_mm.x, points[worst].floor_mm.y,
                             points[worst].pixel.x, points[worst].pixel.y, worst_px),
                 "", 0, 0, "max_rms_px"};
  }
  if (leave_one_out && points.size() > needed) {
    // Each point left out of a fit that starts from the full one, across the cores.
    const std::size_t n = points.size();
    std::vector<double> error(n, 0.0);
    std::vector<std::optional<Error>> failure(n);
    std::atomic<std::size_t> next{0}, done{0};
    std::mutex report;
    auto work = [&]() {
      std::vector<FloorCorrespondence> rest;
      for (std::size_t k = next++; k < n; k = next++) {
        rest.assign(points.begin(), points.end());
        rest.erase(rest.begin() + static_cast<long>(k));
        // Settled when the left-out point's floor position moves by less than a
        // micron from one iteration to the next.
        std::optional<Point2d> last;
        const std::function<bool(const double*)> settled = [&](const double* p) {
          const auto at =
              ImageToFloor(FromParams(options.model, base, p), points[k].pixel);
          const bool still = at && last && Distance(*at, *last) < 1e-3;
          last = at;
          return still;
        };
        Result<Fit> f = Refine(rest, options, base, false, fit->params, false, &settled);
        if (!f) {
          failure[k] = f.error();
        } else {
          const auto back = ImageToFloor(
              FromParams(options.model, base, f->params.data()), points[k].pixel);
          error[k] = back ? Distance(*back, points[k].floor_mm)
                          : std::numeric_limits<double>::infinity();
        }
        const std::size_t finished = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(report);
          progress(finished, n);
        }
      }
    };
    const unsigned threads =
        std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(),
                                        static_cast<unsigned>(n / 8 + 1)));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (std::size_t k = 0; k < n; ++k) {
      if (failure[k]) return *failure[k];
      s.loo_mean_error_mm += error[k] / n;
    }
  }
  return s;
}

nlohmann::json FloorSummary::ToJson() const {
  const FloorCalibration& f = calibration;
  nlohmann::json j;
  j["model"] = f.model == FloorModel::kPlanar ? "planar" : "pose";
  j["points"] = error_mm.size();
  j["rms_px"] = rms_px;
  j["mean_error_mm"] = mean_error_mm;
  j["max_error_mm"] = max_error_mm;
  j["loo_mean_error_mm"] = loo_mean_error_mm;
  j["fx"] = f.camera.fx;
  j["fy"] = f.camera.fy;
  j["cx"] = f.camera.cx;
  j["cy"] = f.camera.cy;
  j["distortion"] = f.camera.distortion;
  j["rotation_vector"] = f.rotation;
  j["translation_vector_mm"] = f.translation;
  return j;
}

std::string FloorSummary::BriefReport() const {
  const FloorCalibration& f = calibration;
  std::string out = fmt::format(
      "topocover calibrate floor: {} model, {} points\n",
      f.model == FloorModel::kPlanar ? "planar (Tsai-like)" : "pose (known intrinsics)",
      error_mm.size());
  out += fmt::format("  reprojection RMS          {:.3f} px\n", rms_px);
  out += fmt::format("  floor error mean / max    {:.3f} / {:.3f} mm\n", mean_error_mm,
                     max_error_mm);
  out += fmt::format("  leave-one-out mean error  {:.3f} mm\n", loo_mean_error_mm);
  out += fmt::format("  f {:.2f} {:.2f}  c {:.2f} {:.2f}  k1 {:.5f} k2 {:.5f}\n",
                     f.camera.fx, f.camera.fy, f.camera.cx, f.camera.cy,
                     f.camera.distortion[0], f.camera.distortion[1]);
  out += fmt::format("  camera height above the floor {:.1f} mm\n", CameraHeightMm(f));
  return out;
}

cv::Mat DrawFloorCheck(const cv::Mat& image,
                       const std::vector<FloorCorrespondence>& points,
                       const FloorCalibration& calibration) {
  cv::Mat out = image.clone();
  for (const FloorCorrespondence& p : points) {
    const Point2d r = FloorToImage(calibration, p.floor_mm);
    const cv::Point measured(cvRound(p.pixel.x), cvRound(p.pixel.y));
    const cv::Point back(cvRound(r.x), cvRound(r.y));
    cv::circle(out, measured, 4, cv::Scalar(0, 200, 0), 1, cv::LINE_AA);
    cv::line(out, measured, back, cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
    cv::drawMarker(out, back, cv::Scalar(0, 0, 255), cv::MARKER_CROSS, 7, 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace topocover
