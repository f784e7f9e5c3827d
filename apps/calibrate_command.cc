// topocover calibrate intrinsics | floor: fit the camera and the floor plane.
#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/chessboard.h"
#include "topocover/calibration/intrinsics.h"
#include "topocover/core/json_text.h"

#include "cli.h"
#include <fmt/core.h>
#include <glob.h>

#include <algorithm>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct IntrinsicsArgs {
  std::string images;
  std::string board = "9x6";
  double square_mm = 25.0;
  IntrinsicsOptions options;
  std::string out;
  bool json = false;
};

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

int Fail(int code, const std::string& m) {
  std::cerr << "topocover calibrate intrinsics: " << m << "\n";
  return code;
}

int RunIntrinsics(const IntrinsicsArgs& a) {
  Result<BoardSpec> board = ParseBoardSpec(a.board, a.square_mm);
  if (!board) return Fail(kExitBadInput, "--board: " + board.error().message);
  const std::vector<std::string> files = Glob(a.images);
  if (files.empty())
    return Fail(kExitBadInput, "--images: no file matches '" + a.images + "'");
  const ChessboardViews found = FindChessboards(files, *board);
  for (const std::string& why : found.skipped) Fail(0, "warning: " + why + " (skipped)");
  if (found.views.size() < 3) {
    return Fail(kExitBadInput, fmt::format("--images: only {} of {} images show the "
                                           "board; at least 3 are needed",
                                           found.views.size(), files.size()));
  }
  Result<IntrinsicsSummary> s = CalibrateIntrinsics(found.views, *board, a.options);
  if (!s) return Fail(kExitFailure, s.error().ToString());
  if (!a.out.empty()) {
    if (Status w = WriteIntrinsicsYaml(a.out, *s); !w)
      return Fail(kExitFailure, "--out: " + w.error().ToString());
  }
  if (a.json) {
    std::cout << JsonText(s->ToJson(found.views), 2) << "\n";
  } else {
    fmt::print("topocover calibrate intrinsics: {} of {} images used\n",
               found.views.size(), files.size());
    std::cout << s->FullReport(found.views);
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
  in->add_flag("--fix-aspect", ia->options.fix_aspect_ratio, "Keep fx = fy");
  in->add_flag("--fix-principal-point", ia->options.fix_principal_point,
               "Keep cx, cy at the image centre");
  in->add_flag("--zero-tangential", ia->options.zero_tangential, "Keep p1 = p2 = 0");
  in->add_flag("--fix-k3", ia->options.fix_k3, "Keep k3 = 0");
  in->add_option("--robust-loss", ia->options.robust_loss_px,
                 "Huber loss scale in pixels (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  in->add_option("--out", ia->out, "OpenCV YAML file to write (camera.yml)");
  in->add_flag("--json", ia->json, "Print a JSON summary");
  const Runner floor = AddFloorCommand(*cal);
  return [in, ia, floor]() { return in->parsed() ? RunIntrinsics(*ia) : floor(); };
}

}  // namespace topocover::cli
