// topocover metrics: C and L of a real run from its path and its arena.
#include "topocover/core/json_text.h"
#include "topocover/evaluation/evaluate_path.h"
#include "topocover/khepera/trial_log.h"
#include "topocover/vision/image_file.h"
#include "topocover/vision/renderer.h"
#include "topocover/vision/track_video.h"

#include "arena_flags.h"
#include "cli.h"
#include "footprint_flags.h"
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct MetricsArgs {
  std::string path, truth, out, log, composite;
  ArenaFlags arena;
  double dx_mm = 55.0, diameter_mm = 55.0, mm_per_px = 2.0;
  SameRunOptions same_run;
  FootprintFlags footprint;
  bool json = false;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover metrics: " << m << "\n";
  return code;
}

// The run's path, its encoders and its composite, as the flags name them.
Result<PathRunInputs> ReadInputs(const MetricsArgs& a) {
  PathRunInputs in;
  in.path_source = a.truth.empty() ? a.path : a.truth;
  in.path_kind = a.truth.empty() ? "path" : "truth";
  if (!a.path.empty()) {
    Result<std::vector<TrackPoint>> p = ReadPathCsv(a.path);
    if (!p) return Error{"--path: " + p.error().ToString(), ""};
    in.path_mm = FloorPositions(*p);
    for (const TrackPoint& q : *p) in.times_s.push_back(q.t_s);
  } else if (!a.truth.empty()) {
    Result<PathRunInputs> t = TruthRunInputs(a.truth);
    if (!t) return Error{"--truth: " + t.error().ToString(), ""};
    in.path_mm = std::move(t->path_mm);
    in.times_s = std::move(t->times_s);
  }
  if (!a.log.empty()) {
    Result<khepera::TrialLogSummary> t = khepera::ReadTrialLog(a.log);
    if (!t) return Error{"--log: " + t.error().ToString(), ""};
    in.encoders = EncoderPath{a.log, t->encoder_path_mm, t->odometry_mm, t->partial};
  }
  if (!a.composite.empty()) {
    in.composite = cv::imread(a.composite, cv::IMREAD_GRAYSCALE);
    if (in.composite->empty())
      return Error{"--composite: cannot read the image", a.composite};
    in.composite_source = a.composite;
  }
  return in;
}

int RunMetrics(const MetricsArgs& a) {
  if (!a.path.empty() && !a.truth.empty())
    return Fail(kExitBadInput, "give --path or --truth, not both");
  if (a.path.empty() && a.truth.empty() && (a.composite.empty() || a.log.empty())) {
    return Fail(kExitBadInput,
                "give --path or --truth (C and ||Pa|| from the path), or --composite "
                "IMG with --log FILE (C from the image, ||Pa|| from the encoders)");
  }
  PathRunOptions o;
  Result<Footprint> footprint = FootprintFrom(a.footprint, a.diameter_mm);
  if (!footprint) return Fail(kExitBadInput, footprint.error().ToString());
  o.footprint = *footprint;
  o.dx_mm = a.dx_mm;
  o.mm_per_px = a.mm_per_px;
  o.same_run = a.same_run;
  Result<ArenaFloor> floor = ArenaFloorFrom(a.arena, a.diameter_mm);
  if (!floor) return Fail(kExitBadInput, "--arena: " + floor.error().ToString());
  Result<PathRunInputs> inputs = ReadInputs(a);
  if (!inputs) return Fail(kExitBadInput, inputs.error().ToString());
  Result<PathRunEvaluation> e =
      EvaluatePathRun(std::move(*floor), a.arena.file, *inputs, o);
  if (!e) return Fail(kExitBadInput, e.error().ToString());
  if (!a.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    const std::string png =
        (std::filesystem::path(a.out) / "path_composite.png").string();
    if (Status w = WriteImageFile(png, e->composite); !w)
      return Fail(kExitFailure, w.error().ToString());
    const std::string heat = (std::filesystem::path(a.out) / "heat_map.png").string();
    if (!e->heat_map.empty()) {
      if (Status w = WriteImageFile(heat, e->heat_map); !w)
        return Fail(kExitFailure, w.error().ToString());
    }
  }
  std::cout << (a.json ? JsonText(e->ToJson(), 2) + "\n" : e->BriefReport());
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
  cmd->add_option("--log-shape-tolerance-mm", a->same_run.shape_tolerance_mm,
                  "With --log and a path: the log's odometry, aligned onto the path, "
                  "within this RMS of it")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 1e6));
  cmd->add_option("--log-composite-tolerance-mm", a->same_run.composite_tolerance_mm,
                  "With --log and --composite: the log's sweep (its odometry placed at "
                  "the arena's start) and the composite's cover each within this of the "
                  "other for 90% of their area (allow for the odometry's drift)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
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
  cmd->add_option("--out", a->out,
                  "Folder for path_composite.png and heat_map.png (the passes)");
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  return [a]() { return RunMetrics(*a); };
}

}  // namespace topocover::cli
