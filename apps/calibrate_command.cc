// topocover calibrate intrinsics | floor: fit the camera and the floor plane.
#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/chessboard.h"
#include "topocover/calibration/intrinsics.h"

#include "cli.h"
#include <fmt/core.h>
#include <glob.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct IntrinsicsArgs {
  std::string images;
  std::string board = "9x6";
  double square_mm = 25.0;
  bool fix_aspect = false;
  bool fix_principal_point = false;
  bool zero_tangential = false;
  bool fix_k3 = false;
  double robust_loss_px = 0.0;
  std::string out;
  bool json = false;
};

Result<BoardSpec> ParseBoard(const std::string& text, double square_mm) {
  BoardSpec b;
  b.square_mm = square_mm;
  char x = 0;
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%dx%d%n", &b.cols, &b.rows, &consumed) != 2 ||
      consumed != static_cast<int>(text.size())) {
    (void)x;
    return Error{"expected inner corners as COLSxROWS (e.g. 9x6), got '" + text + "'",
                 "--board"};
  }
  std::string why;
  if (!b.IsValid(&why)) return Error{why, "--board"};
  return b;
}

std::vector<std::string> Glob(const std::string& pattern) {
  std::vector<std::string> files;
  glob_t g{};
  if (glob(pattern.c_str(), 0, nullptr, &g) == 0) {
    for (std::size_t k = 0; k < g.gl_pathc; ++k) files.emplace_back(g.gl_pathv[k]);
  }
  globfree(&g);
  std::sort(files.begin(), files.end());
  return files;
}

int RunIntrinsics(const IntrinsicsArgs& a) {
  Result<BoardSpec> board = ParseBoard(a.board, a.square_mm);
  if (!board) {
    std::cerr << "topocover calibrate intrinsics: " << board.error().ToString() << "\n";
    return kExitBadInput;
  }
  const std::vector<std::string> files = Glob(a.images);
  if (files.empty()) {
    std::cerr << "topocover calibrate intrinsics: --images: no file matches '" << a.images
              << "'\n";
    return kExitBadInput;
  }
  std::vector<ChessboardView> views;
  std::vector<std::string> used;
  for (const std::string& f : files) {
    Result<ChessboardView> v = FindChessboard(f, *board);
    if (!v) {
      std::cerr << "topocover calibrate intrinsics: warning: " << v.error().ToString()
                << " (skipped)\n";
      continue;
    }
    if (!views.empty() && (v->width != views[0].width || v->height != views[0].height)) {
      std::cerr << "topocover calibrate intrinsics: warning: " << f << ": size "
                << v->width << " x " << v->height
                << " differs from the first view's (skipped)\n";
      continue;
    }
    views.push_back(std::move(*v));
    used.push_back(f);
  }
  if (views.size() < 3) {
    std::cerr << "topocover calibrate intrinsics: only " << views.size() << " of "
              << files.size() << " images show the board; at least 3 are needed\n";
    return kExitBadInput;
  }
  IntrinsicsOptions o;
  o.fix_aspect_ratio = a.fix_aspect;
  o.fix_principal_point = a.fix_principal_point;
  o.zero_tangential = a.zero_tangential;
  o.fix_k3 = a.fix_k3;
  o.robust_loss_px = a.robust_loss_px;
  Result<IntrinsicsSummary> s = CalibrateIntrinsics(views, *board, o);
  if (!s) {
    std::cerr << "topocover calibrate intrinsics: " << s.error().ToString() << "\n";
    return kExitFailure;
  }
  if (!a.out.empty()) {
    CameraYamlExtras extras;
    extras.avg_reprojection_error = s->rms_px;
    extras.per_view_reprojection_errors = s->per_view_rms_px;
    extras.sigma.assign(s->sigma.begin(), s->sigma.end());
    if (Status w = WriteCameraYaml(a.out, s->camera, extras); !w) {
      std::cerr << "topocover calibrate intrinsics: " << w.error().ToString() << "\n";
      return kExitFailure;
    }
  }
  const CameraIntrinsics& c = s->camera;
  if (a.json) {
    nlohmann::json j;
    j["views_used"] = views.size();
    j["images"] = used;
    j["rms_px"] = s->rms_px;
    j["per_view_rms_px"] = s->per_view_rms_px;
    j["outlier_views"] = nlohmann::json::array();
    for (int k : s->outlier_views) j["outlier_views"].push_back(used[k]);
    j["fx"] = c.fx;
    j["fy"] = c.fy;
    j["cx"] = c.cx;
    j["cy"] = c.cy;
    j["distortion"] = c.distortion;
    j["image_width"] = c.width;
    j["image_height"] = c.height;
    j["sigma"] = {{"fx", s->sigma[0]}, {"fy", s->sigma[1]}, {"cx", s->sigma[2]},
                  {"cy", s->sigma[3]}, {"k1", s->sigma[4]}, {"k2", s->sigma[5]},
                  {"p1", s->sigma[6]}, {"p2", s->sigma[7]}, {"k3", s->sigma[8]}};
    j["iterations"] = s->iterations;
    j["converged"] = s->converged;
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print("topocover calibrate intrinsics: {} of {} images used\n", views.size(),
               files.size());
    fmt::print("  fx {:10.3f} +- {:.3f}   fy {:10.3f} +- {:.3f}\n", c.fx, s->sigma[0],
               c.fy, s->sigma[1]);
    fmt::print("  cx {:10.3f} +- {:.3f}   cy {:10.3f} +- {:.3f}\n", c.cx, s->sigma[2],
               c.cy, s->sigma[3]);
    fmt::print("  k1 {:.5f}  k2 {:.5f}  p1 {:.6f}  p2 {:.6f}  k3 {:.5f}\n",
               c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3],
               c.distortion[4]);
    fmt::print("  RMS reprojection error {:.4f} px\n", s->rms_px);
    for (std::size_t k = 0; k < views.size(); ++k) {
      const bool outlier = std::find(s->outlier_views.begin(), s->outlier_views.end(),
                                     static_cast<int>(k)) != s->outlier_views.end();
      fmt::print("    {:<40} {:.4f} px{}\n", used[k], s->per_view_rms_px[k],
                 outlier ? "  OUTLIER" : "");
    }
    if (!a.out.empty()) fmt::print("  written: {}\n", a.out);
  }
  return kExitOk;
}

}  // namespace

Runner AddCalibrateCommand(CLI::App& app) {
  CLI::App* cal =
      app.add_subcommand("calibrate", "Calibrate the camera (intrinsics) or the floor");
  cal->require_subcommand(1);
  auto ia = std::make_shared<IntrinsicsArgs>();
  CLI::App* in =
      cal->add_subcommand("intrinsics", "Intrinsics from chessboard images (Ceres)");
  in->add_option("--images", ia->images, "Glob of the chessboard images, quoted")
      ->required();
  in->add_option("--board", ia->board, "Inner corners COLSxROWS")->capture_default_str();
  in->add_option("--square-mm", ia->square_mm, "Square side in mm")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  in->add_flag("--fix-aspect", ia->fix_aspect, "Keep fx = fy");
  in->add_flag("--fix-principal-point", ia->fix_principal_point,
               "Keep cx, cy at the image centre");
  in->add_flag("--zero-tangential", ia->zero_tangential, "Keep p1 = p2 = 0");
  in->add_flag("--fix-k3", ia->fix_k3, "Keep k3 = 0");
  in->add_option("--robust-loss", ia->robust_loss_px,
                 "Huber loss scale in pixels (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  in->add_option("--out", ia->out, "OpenCV YAML file to write (camera.yml)");
  in->add_flag("--json", ia->json, "Print a JSON summary");
  const Runner floor = AddFloorCommand(*cal);
  return [in, ia, floor]() { return in->parsed() ? RunIntrinsics(*ia) : floor(); };
}

}  // namespace topocover::cli
