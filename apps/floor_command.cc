// topocover calibrate floor: the floor plane from point correspondences.
#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/floor.h"

#include "cli.h"
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct FloorArgs {
  std::string points;
  std::string camera;
  std::string out;
  std::string image;
  std::string check;
  int radial_terms = 2;
  bool fix_principal_point = false;
  int width = 640, height = 480;
  bool json = false;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover calibrate floor: " << m << "\n";
  return code;
}

int RunFloor(const FloorArgs& a) {
  Result<std::vector<FloorCorrespondence>> points = LoadFloorPoints(a.points);
  if (!points) return Fail(kExitBadInput, points.error().ToString());
  std::optional<CameraIntrinsics> camera;
  if (!a.camera.empty()) {
    Result<CameraIntrinsics> c = ReadCameraYaml(a.camera);
    if (!c) return Fail(kExitBadInput, c.error().ToString());
    camera = *c;
  }
  cv::Mat image;
  if (!a.image.empty()) {
    image = cv::imread(a.image, cv::IMREAD_COLOR);
    if (image.empty()) return Fail(kExitBadInput, a.image + ": cannot read the image");
  }
  FloorOptions o;
  o.model = camera ? FloorModel::kPose : FloorModel::kPlanar;
  o.radial_terms = a.radial_terms;
  o.fix_principal_point = a.fix_principal_point;
  o.image_width = image.empty() ? a.width : image.cols;
  o.image_height = image.empty() ? a.height : image.rows;
  if (camera && !image.empty() &&
      (camera->width != image.cols || camera->height != image.rows)) {
    return Fail(
        kExitBadInput,
        fmt::format("{} is {} x {} but the camera {} was calibrated at {} x {}", a.image,
                    image.cols, image.rows, a.camera, camera->width, camera->height));
  }
  Result<FloorSummary> s = CalibrateFloor(*points, o, camera ? &*camera : nullptr);
  if (!s) return Fail(kExitBadInput, s.error().ToString());
  if (!a.out.empty()) {
    if (Status w = WriteFloorYaml(a.out, *s); !w)
      return Fail(kExitFailure, w.error().ToString());
  }
  if (!a.check.empty()) {
    if (image.empty()) return Fail(kExitBadInput, "--check needs --image");
    for (const FloorCorrespondence& p : *points) {
      const Point2d r = FloorToImage(s->calibration, p.floor_mm);
      const cv::Point measured(cvRound(p.pixel.x), cvRound(p.pixel.y));
      const cv::Point back(cvRound(r.x), cvRound(r.y));
      cv::circle(image, measured, 4, cv::Scalar(0, 200, 0), 1, cv::LINE_AA);
      cv::line(image, measured, back, cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
      cv::drawMarker(image, back, cv::Scalar(0, 0, 255), cv::MARKER_CROSS, 7, 1,
                     cv::LINE_AA);
    }
    if (!cv::imwrite(a.check, image))
      return Fail(kExitFailure, a.check + ": cannot write");
  }
  const FloorCalibration& f = s->calibration;
  if (a.json) {
    nlohmann::json j;
    j["model"] = f.model == FloorModel::kPlanar ? "planar" : "pose";
    j["points"] = points->size();
    j["rms_px"] = s->rms_px;
    j["mean_error_mm"] = s->mean_error_mm;
    j["max_error_mm"] = s->max_error_mm;
    j["loo_mean_error_mm"] = s->loo_mean_error_mm;
    j["fx"] = f.camera.fx;
    j["fy"] = f.camera.fy;
    j["cx"] = f.camera.cx;
    j["cy"] = f.camera.cy;
    j["distortion"] = f.camera.distortion;
    j["rotation_vector"] = f.rotation;
    j["translation_vector_mm"] = f.translation;
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print(
        "topocover calibrate floor: {} model, {} points\n",
        f.model == FloorModel::kPlanar ? "planar (Tsai-like)" : "pose (known intrinsics)",
        points->size());
    fmt::print("  reprojection RMS          {:.3f} px\n", s->rms_px);
    fmt::print("  floor error mean / max    {:.3f} / {:.3f} mm\n", s->mean_error_mm,
               s->max_error_mm);
    fmt::print("  leave-one-out mean error  {:.3f} mm\n", s->loo_mean_error_mm);
    fmt::print("  f {:.2f} {:.2f}  c {:.2f} {:.2f}  k1 {:.5f} k2 {:.5f}\n", f.camera.fx,
               f.camera.fy, f.camera.cx, f.camera.cy, f.camera.distortion[0],
               f.camera.distortion[1]);
    fmt::print("  camera height above the floor {:.1f} mm\n", std::abs(f.translation[2]));
  }
  return kExitOk;
}

}  // namespace

Runner AddFloorCommand(CLI::App& calibrate) {
  auto a = std::make_shared<FloorArgs>();
  CLI::App* cmd = calibrate.add_subcommand(
      "floor",
      "The floor plane from floor-mm / pixel correspondences (CSV or SwisTrack XML)");
  cmd->add_option("--points", a->points,
                  "Correspondences: .csv (x_mm,y_mm,u_px,v_px) or .xml")
      ->required();
  cmd->add_option(
      "--camera", a->camera,
      "Intrinsics (OpenCV YAML): fit only the camera's pose; without it the planar "
      "model fits the camera from the points");
  cmd->add_option("--out", a->out, "floor.yml to write");
  cmd->add_option("--image", a->image, "An image of the view (its size is the camera's)");
  cmd->add_option("--check", a->check,
                  "PNG with every point and its reprojection (needs --image)");
  cmd->add_option("--radial-terms", a->radial_terms, "Planar model: 1 (Tsai) or 2")
      ->capture_default_str()
      ->check(CLI::Range(1, 2));
  cmd->add_flag("--fix-principal-point", a->fix_principal_point,
                "Planar model: keep the principal point at the image centre");
  cmd->add_option("--width", a->width, "Image width when there is no --image")
      ->capture_default_str();
  cmd->add_option("--height", a->height, "Image height when there is no --image")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  return [a]() { return RunFloor(*a); };
}

}  // namespace topocover::cli
