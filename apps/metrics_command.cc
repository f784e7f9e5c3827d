// topocover metrics: C and L of a real run from its path and its arena.
#include "topocover/evaluation/floor_timeline.h"
#include "topocover/evaluation/real_metrics.h"
#include "topocover/evaluation/same_run.h"
#include "topocover/evaluation/swept_region.h"
#include "topocover/khepera/trial_log.h"
#include "topocover/vision/renderer.h"
#include "topocover/vision/track_video.h"

#include "arena_flags.h"
#include "cli.h"
#include "footprint_flags.h"
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace topocover::cli {
namespace {

struct MetricsArgs {
  std::string path, truth, out, log, composite;
  ArenaFlags arena;
  double dx_mm = 55.0, diameter_mm = 55.0, mm_per_px = 2.0;
  FootprintFlags footprint;
  bool json = false;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover metrics: " << m << "\n";
  return code;
}

int RunMetrics(const MetricsArgs& a) {
  const Result<Footprint> footprint = FootprintFrom(a.footprint, a.diameter_mm);
  if (!footprint) return Fail(kExitBadInput, footprint.error().ToString());
  if (!a.path.empty() && !a.truth.empty())
    return Fail(kExitBadInput, "give --path or --truth, not both");
  if (a.path.empty() && a.truth.empty() && (a.composite.empty() || a.log.empty())) {
    return Fail(kExitBadInput,
                "give --path or --truth (C and ||Pa|| from the path), or --composite "
                "IMG with --log FILE (C from the image, ||Pa|| from the encoders)");
  }
  std::optional<khepera::TrialLogSummary> trial;
  if (!a.log.empty()) {
    Result<khepera::TrialLogSummary> t = khepera::ReadTrialLog(a.log);
    if (!t) return Fail(kExitBadInput, t.error().ToString());
    trial = *t;
  }
  Result<ArenaFloor> floor = ArenaFloorFrom(a.arena, a.diameter_mm);
  if (!floor) return Fail(kExitBadInput, floor.error().ToString());
  std::vector<std::optional<Point2d>> path;
  std::vector<double> times;  // of the path's positions, s
  if (a.path.empty() && a.truth.empty()) {
    // No path: the robot's start from the arena file, if it says.
    if (floor->arena.start)
      path.push_back(Point2d{floor->arena.start->x, floor->arena.start->y});
  } else if (!a.path.empty()) {
    Result<std::vector<TrackPoint>> p = ReadPathCsv(a.path);
    if (!p) return Fail(kExitBadInput, p.error().ToString());
    path = FloorPositions(*p);
    for (const TrackPoint& q : *p) times.push_back(q.t_s);
  } else {
    Result<std::vector<TruthPose>> t = LoadTruthCsv(a.truth);
    if (!t) return Fail(kExitBadInput, t.error().ToString());
    for (const TruthPose& p : *t) {
      path.push_back(Point2d{p.x_mm, p.y_mm});
      times.push_back(p.t_s);
    }
  }
  // C counts the floor the body can reach from where the robot was first seen.
  for (const std::optional<Point2d>& p : path) {
    if (!p) continue;
    if (!RestrictToReachable(&*floor, *p)) {
      return Fail(
          kExitBadInput,
          fmt::format("the path's first position ({:.0f}, {:.0f}) mm is not where "
                      "the robot fits in the arena {}; check the arena's origin",
                      p->x, p->y, a.arena.file));
    }
    break;
  }
  double length = 0;
  int outside = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k]) continue;
    const Point2d& p = *path[k];
    if (p.x < floor->arena.min_mm.x || p.y < floor->arena.min_mm.y ||
        p.x > floor->arena.max_mm.x || p.y > floor->arena.max_mm.y) {
      ++outside;
    }
    if (k > 0 && path[k - 1]) length += Distance(*path[k - 1], p);
  }
  if (!path.empty() && outside > static_cast<int>(path.size()) / 10) {
    return Fail(kExitBadInput,
                fmt::format("{} of {} positions lie outside the arena {} (does its "
                            "origin match the floor calibration?)",
                            outside, path.size(), a.arena.file));
  }
  Result<ArenaRaster> raster = DrawArena(*floor, a.mm_per_px);
  if (!raster) return Fail(kExitBadInput, raster.error().ToString());
  cv::Mat image;  // the composite as a picture (and C's source with --composite)
  if (!a.composite.empty()) {
    // A composite image on the arena's raster (evaluate's path_composite.png or
    // appearance_composite.png, or one made elsewhere): covered where not white.
    const cv::Mat img = cv::imread(a.composite, cv::IMREAD_GRAYSCALE);
    if (img.empty()) return Fail(kExitBadInput, a.composite + ": cannot read the image");
    if (img.size() != raster->free.size()) {
      return Fail(kExitBadInput,
                  fmt::format("{}: the composite is {} x {} px but the arena's raster at "
                              "{} mm/px is {} x {}",
                              a.composite, img.cols, img.rows, a.mm_per_px,
                              raster->free.cols, raster->free.rows));
    }
    image = img < 250;
  } else {
    image = PathComposite(path, *footprint, raster->raster);
  }
  if (trial && path.size() > 1) {
    if (Status same = CheckSameRun(trial->encoder_path_mm, trial->odometry_mm, a.log,
                                   path, length, a.truth.empty() ? a.path : a.truth);
        !same) {
      return Fail(kExitBadInput, same.error().ToString());
    }
  }
  // ||Pa||: the trial's encoders when its log is given, else the path's length.
  const double pa = trial ? trial->encoder_path_mm : length;
  const RealRunMetrics m =
      a.composite.empty()
          ? ComputeRealRunMetrics(*floor,
                                  SweptRegion(path, *footprint, a.arena.arc_tolerance_mm),
                                  pa, a.dx_mm)
          : ComputeRealRunMetricsFromImage(*floor, *raster, image, pa, a.dx_mm);
  if (!a.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    const cv::Mat shade = ShadeComposite(image, *raster);
    const std::string png =
        (std::filesystem::path(a.out) / "path_composite.png").string();
    if (!cv::imwrite(png, shade)) return Fail(kExitFailure, png + ": cannot write");
  }
  auto opt = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  if (a.json) {
    nlohmann::json j;
    j["C"] = m.metrics.coverage;
    j["L0"] = opt(m.metrics.l0);
    j["L"] = opt(m.metrics.l);
    j["path_length_mm"] = pa;
    j["path_source"] = trial ? "encoders" : (a.truth.empty() ? "path" : "truth");
    j["coverage_source"] =
        !a.composite.empty() ? "composite" : (a.truth.empty() ? "path" : "truth");
    if (trial) {
      j["encoder_path_mm"] = trial->encoder_path_mm;
      j["floor_path_mm"] = length;
      j["path_difference_mm"] = trial->encoder_path_mm - length;
      j["log_partial"] = trial->partial;
    }
    j["minimal_path_mm"] = m.metrics.minimal_path_length;
    j["covered_mm2"] = m.covered_mm2;
    j["coverable_mm2"] = m.coverable_mm2;
    j["dx_mm"] = a.dx_mm;
    if (path.size() > 1) {
      // Over the course of the run (docs/metrics.md), C(t) ending at the exact C.
      Result<RunCoverage> c = FloorCoverage(path, times, footprint->diameter_mm, *raster);
      if (!c) return Fail(kExitFailure, c.error().ToString());
      j.update(CoverageJson(ScaledTo(std::move(*c), m.metrics.coverage), "_mm"));
    }
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print("topocover metrics: C {:.2f}%  L0 {}  L {}\n", 100 * m.metrics.coverage,
               m.metrics.l0 ? fmt::format("{:.3f}", *m.metrics.l0) : "n/a",
               m.metrics.l ? fmt::format("{:.3f}", *m.metrics.l) : "n/a");
    fmt::print("  path {:.1f} mm ({}), minimal path {:.1f} mm (strips of {:.0f} mm)\n",
               pa, trial ? "encoders" : "floor path", m.metrics.minimal_path_length,
               a.dx_mm);
    if (trial) {
      fmt::print("  floor path {:.1f} mm: the encoders say {:+.1f} mm more\n", length,
                 trial->encoder_path_mm - length);
    }
    fmt::print("  covered {:.0f} of {:.0f} mm^2\n", m.covered_mm2, m.coverable_mm2);
  }
  return kExitOk;
}

}  // namespace

Runner AddMetricsCommand(CLI::App& app) {
  auto a = std::make_shared<MetricsArgs>();
  CLI::App* cmd =
      app.add_subcommand("metrics", "C and L of a real run from its path and arena");
  cmd->add_option("--path", a->path, "The tracker's path.csv (x_mm, y_mm)");
  cmd->add_option("--truth", a->truth, "Or a truth CSV (t_s, x_mm, y_mm, theta_rad)");
  cmd->add_option("--composite", a->composite,
                  "C from a composite image on the arena's raster (covered: not white), "
                  "e.g. evaluate's appearance_composite.png");
  cmd->add_option("--log", a->log,
                  "A topocover khepera trial log: ||Pa|| from its encoders (the floor "
                  "path's length is reported beside it)");
  AddArenaFlags(cmd, &a->arena);
  cmd->add_option("--dx-mm", a->dx_mm, "Inter-strip distance of ||Pm||")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--robot-diameter-mm", a->diameter_mm, "Footprint diameter")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  AddFootprintFlags(cmd, &a->footprint);
  cmd->add_option("--mm-per-px", a->mm_per_px,
                  "Resolution of the composite's picture (and of C with --composite)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", a->out, "Folder for path_composite.png");
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  return [a]() { return RunMetrics(*a); };
}

}  // namespace topocover::cli
