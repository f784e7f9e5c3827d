// topocover calibrate floor: the floor plane from point correspondences.
#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/floor.h"
#include "topocover/core/json_text.h"

#include "cli.h"
#include "progress.h"
#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <functional>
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
  double max_rms_px = FloorOptions{}.max_rms_px;
  bool json = false;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover calibrate floor: " << m << "\n";
  return code;
}

int RunFloor(const FloorArgs& a) {
  Result<std::vector<FloorCorrespondence>> points = LoadFloorPoints(a.points);
  if (!points) return Fail(kExitBadInput, "--points: " + points.error().ToString());
  std::optional<CameraIntrinsics> camera;
  if (!a.camera.empty()) {
    Result<CameraIntrinsics> c = ReadCameraYaml(a.camera);
    if (!c) return Fail(kExitBadInput, "--camera: " + c.error().ToString());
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
  o.max_rms_px = a.max_rms_px;
  // The leave-one-out fits, one per point, with progress on a terminal.
  const auto t0 = std::chrono::steady_clock::now();
  std::function<void(std::size_t, std::size_t)> progress;
  if (ProgressShown()) {
    progress = [t0](std::size_t done, std::size_t total) {
      ShowProgress(
          static_cast<long long>(done), static_cast<long long>(total),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          "leave-one-out fits");
    };
  }
  Result<FloorSummary> s =
      CalibrateFloor(*points, o, camera ? &*camera : nullptr, true, progress);
  if (progress) std::cerr << "\n";
  if (!s) {
    return Fail(kExitBadInput,
                (s.error().option == "max_rms_px" ? "--points (or --max-rms-px): "
                                                  : "--points: ") +
                    s.error().ToString());
  }
  if (!a.out.empty()) {
    if (Status w = WriteFloorYaml(a.out, *s); !w)
      return Fail(kExitFailure, "--out: " + w.error().ToString());
  }
  if (!a.check.empty()) {
    if (image.empty()) return Fail(kExitBadInput, "--check needs --image");
    if (!cv::imwrite(a.check, DrawFloorCheck(image, *points, s->calibration)))
      return Fail(kExitFailure, "--check: " + a.check + ": cannot write");
  }
  std::cout << (a.json ? JsonText(s->ToJson(), 2) + "\n" : s->BriefReport());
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
  cmd->add_option("--max-rms-px", a->max_rms_px,
                  "Refuse a fit whose reprojection RMS is above this, naming the worst "
                  "point")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1e6));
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
