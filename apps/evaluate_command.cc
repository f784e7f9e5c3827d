// topocover evaluate: a coverage trial's video in, its C and L out, with both
// composite images compared and a report.
#include "topocover/calibration/floor.h"
#include "topocover/core/json_text.h"
#include "topocover/evaluation/evaluate_trial.h"
#include "topocover/khepera/trial_log.h"

#include "arena_flags.h"
#include "cli.h"
#include "footprint_flags.h"
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

struct EvaluateArgs {
  std::string video, floor, camera, out, log;
  ArenaFlags arena;
  FootprintFlags footprint;
  bool json = false;
  TrialEvaluationOptions options;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover evaluate: " << m << "\n";
  return code;
}

int RunEvaluate(EvaluateArgs a) {
  TrialInputs in;
  in.video = a.video;
  in.arena_file = a.arena.file;
  const Result<Footprint> footprint =
      FootprintFrom(a.footprint, a.options.robot_diameter_mm);
  if (!footprint) return Fail(kExitBadInput, footprint.error().ToString());
  in.footprint = *footprint;
  Result<FloorCalibration> floor = ReadFloorWithCamera(a.floor, a.camera);
  if (!floor) return Fail(kExitBadInput, floor.error().ToString());
  in.floor = *floor;
  in.floor_file = a.floor;
  in.camera_file = a.camera;
  if (!a.log.empty()) {
    Result<khepera::TrialLogSummary> t = khepera::ReadTrialLog(a.log);
    if (!t) return Fail(kExitBadInput, "--log: " + t.error().ToString());
    in.log = TrialLogFacts{a.log, t->encoder_path_mm, t->odometry_mm, t->partial};
  }
  Result<ArenaFloor> arena = ArenaFloorFrom(a.arena, a.options.robot_diameter_mm);
  if (!arena) return Fail(kExitBadInput, "--arena: " + arena.error().ToString());
  in.arena = std::move(*arena);
  TrialEvaluationOptions& o = a.options;
  o.intervals.arc_tolerance_mm = std::max(a.arena.arc_tolerance_mm, 0.01);
  Result<TrialEvaluation> e = EvaluateTrial(std::move(in), o, a.out);
  if (!e) {
    const std::string flag =
        e.error().option == "visible_only" ? " (--visible-only)" : "";
    return Fail(kExitBadInput, e.error().ToString() + flag);
  }
  if (a.json) {
    std::cout << JsonText(e->ToJson(), 2) << "\n";
  } else {
    fmt::print("topocover evaluate: {}\n", e->BriefReport());
    fmt::print("  report: {}\n", (fs::path(a.out) / "report.html").string());
  }
  if (e->damage) return Fail(kExitFailure, *e->damage);
  return kExitOk;
}

}  // namespace

Runner AddEvaluateCommand(CLI::App& app) {
  auto a = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Track a trial's video, build both composites, compute C and L");
  cmd->add_option("video", a->video, "The trial's overhead video")->required();
  cmd->add_option("--floor", a->floor, "floor.yml (camera and floor)")->required();
  cmd->add_option("--camera", a->camera, "Intrinsics replacing the floor file's");
  AddArenaFlags(cmd, &a->arena);
  cmd->add_flag("--visible-only", a->options.visible_only,
                "Measure only the coverable floor in the camera's view (reports the "
                "fraction left out) instead of refusing");
  cmd->add_option("--background", a->options.background,
                  "Background image (default: median of frames)");
  cmd->add_option("--robot-diameter-mm", a->options.robot_diameter_mm,
                  "The robot's diameter on the floor")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--robot-height-mm", a->options.robot_height_mm,
                  "Height of the robot's top above the floor: pixels are projected onto "
                  "that plane")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  AddFootprintFlags(cmd, &a->footprint);
  cmd->add_option("--dx-mm", a->options.dx_mm, "Inter-strip distance of ||Pm||")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mm-per-px", a->options.mm_per_px,
                  "Resolution of the composites' pictures and of the appearance "
                  "composite")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-gap", a->options.max_gap_s,
                  "Bridge tracking losses up to this long, s")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--resamples", a->options.intervals.resamples,
                  "Resamples for the C and L intervals")
      ->capture_default_str()
      ->check(CLI::Range(10, 1000));
  cmd->add_option("--resample-mm-per-px", a->options.intervals.raster_mm_per_px,
                  "Each resample's change to C measured on a raster of this resolution "
                  "(0: each resample's exact sweep, about 0.1 s each)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--min-track-sigma-px", a->options.intervals.min_track_sigma_px,
                  "The intervals move each frame by its fit's standard error, at least "
                  "this (px)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--robot-height-sigma-mm", a->options.intervals.height_sigma_mm,
                  "The robot height's uncertainty for the intervals (1 sigma, mm)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option(
      "--log", a->log,
      "The trial's topocover khepera log: its encoder path is reported beside "
      "the video's");
  cmd->add_option("--appearance-chroma-threshold", a->options.appearance.chroma_threshold,
                  "The appearance composite: a chroma difference (|dCb| + |dCr|) above "
                  "this is the robot's, and a shadow is darker with the floor's chroma "
                  "(0: segment by grey alone)")
      ->capture_default_str()
      ->check(CLI::Range(0, 510));
  cmd->add_option("--out", a->out, "Folder for the report")->required();
  cmd->add_flag("--json", a->json, "Print metrics.json");
  return [a]() { return RunEvaluate(*a); };
}

}  // namespace topocover::cli
