// topocover evaluate: a coverage trial's video in, its C and L out, with both
// composite images compared and a report.
#include "topocover/calibration/camera_yaml.h"
#include "topocover/evaluation/appearance_composite.h"
#include "topocover/evaluation/camera_view.h"
#include "topocover/evaluation/image_path.h"
#include "topocover/evaluation/intervals.h"
#include "topocover/evaluation/real_metrics.h"
#include "topocover/evaluation/same_run.h"
#include "topocover/evaluation/swept_region.h"
#include "topocover/khepera/trial_log.h"
#include "topocover/vision/track_video.h"
#include "topocover/vision/tracker.h"

#include "arena_flags.h"
#include "cli.h"
#include "footprint_flags.h"
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

struct EvaluateArgs {
  std::string video, floor, camera, background, out, log;
  ArenaFlags arena;
  bool visible_only = false;
  double dx_mm = 55.0, diameter_mm = 55.0, mm_per_px = 2.0, height_mm = 0.0;
  FootprintFlags footprint;
  double max_gap_s = 3.0;
  int resamples = 30;
  double min_track_sigma_px = 0.05, height_sigma_mm = 0.0;
  bool json = false;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover evaluate: " << m << "\n";
  return code;
}

int RunEvaluate(const EvaluateArgs& a) {
  const Result<Footprint> footprint = FootprintFrom(a.footprint, a.diameter_mm);
  if (!footprint) return Fail(kExitBadInput, footprint.error().ToString());
  Result<FloorCalibration> floor = ReadFloorYaml(a.floor);
  if (!floor) return Fail(kExitBadInput, floor.error().ToString());
  std::optional<khepera::TrialLogSummary> trial;
  if (!a.log.empty()) {
    Result<khepera::TrialLogSummary> t = khepera::ReadTrialLog(a.log);
    if (!t) return Fail(kExitBadInput, t.error().ToString());
    trial = *t;
  }
  if (!a.camera.empty()) {
    Result<CameraIntrinsics> c = ReadCameraYaml(a.camera);
    if (!c) return Fail(kExitBadInput, c.error().ToString());
    floor->camera = *c;
  }
  Result<ArenaFloor> arena = ArenaFloorFrom(a.arena, a.diameter_mm);
  if (!arena) return Fail(kExitBadInput, arena.error().ToString());
  // The raster is checked now and drawn once the coverable floor is settled.
  if (Result<RectifyOptions> r = ArenaRasterOptions(*arena, a.mm_per_px); !r)
    return Fail(kExitBadInput, r.error().ToString());
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) return Fail(kExitFailure, a.out + ": cannot create: " + ec.message());
  TrackVideoOptions o;
  o.tracker.robot_diameter_mm = a.diameter_mm;
  o.tracker.robot_height_mm = a.height_mm;
  o.background_path = a.background;
  // The appearance composite from the tracking pass's frames (one decode).
  AppearanceAccumulator appearance_acc;
  std::optional<Error> appearance_error;
  // Gated by the track: the foreground region at the tracked robot, nothing where it
  // was lost (an occluder, a shadow or a person's arm elsewhere is not counted).
  o.on_frame = [&](const cv::Mat& grey, const cv::Mat& background, const TrackPoint& p) {
    if (appearance_error || p.lost || !p.floor_mm) return;
    const double radius = ImageRadius(*floor, *p.floor_mm, a.diameter_mm, a.height_mm);
    if (Status s = appearance_acc.AddTracked(grey, background, {p.u_px, p.v_px}, radius);
        !s) {
      appearance_error = Error{s.error().message, a.video};
    }
  };
  Result<TrackVideoResult> track = TrackVideo(a.video, &*floor, o);
  if (!track) return Fail(kExitBadInput, track.error().ToString());
  if (Status s = WritePathCsv((fs::path(a.out) / "path.csv").string(), track->points);
      !s) {
    return Fail(kExitFailure, s.error().ToString());
  }
  // Nothing tracked is not a coverage of 0: the video, its calibration or the robot's
  // size is wrong (path.csv, written above, shows every frame lost).
  if (track->tracked == 0) {
    return Fail(kExitBadInput,
                fmt::format("{}: the robot was not found in any of its {} frames (is it "
                            "the trial's video, with its floor calibration and the "
                            "robot's diameter and height?)",
                            a.video, track->frames));
  }
  // Short losses (an occlusion, a few missed frames) are bridged by a straight line:
  // the robot went on moving; longer ones stay gaps.
  const auto max_gap = static_cast<std::size_t>(
      std::lround(a.max_gap_s * std::max(1.0, track->video_fps)));
  std::vector<ImagePathPoint> image_path;
  image_path.reserve(track->points.size());
  for (const TrackPoint& p : track->points) {
    image_path.push_back(
        {p.lost ? std::nullopt : std::optional<Point2d>({p.u_px, p.v_px}), p.sigma_px});
  }
  const std::vector<std::optional<Point2d>> path =
      FloorPath(image_path, *floor, a.height_mm, max_gap);
  const double length = PathLength(path);
  // C counts the floor the body can reach from where the robot was first seen (the
  // whole arena when that position does not fit: the coverable area is then an
  // upper bound).
  for (const std::optional<Point2d>& p : path) {
    if (p) {
      RestrictToReachable(&*arena, *p);
      break;
    }
  }
  // The coverable floor must be in the camera's view, or be cut to it on request.
  const FloorRegion view = CameraView(*floor);
  const double coverable_mm2 = arena->coverable.AreaMm2();
  const double unseen_mm2 = arena->coverable.Difference(view).AreaMm2();
  const double unseen = coverable_mm2 > 0 ? unseen_mm2 / coverable_mm2 : 0.0;
  if (unseen_mm2 > 1e-6 * coverable_mm2) {
    if (!a.visible_only) {
      return Fail(kExitBadInput,
                  fmt::format("{:.0f} mm^2 ({:.2f}%) of the coverable floor of {} lies "
                              "outside the camera's view; check the arena's origin, or "
                              "measure the part in view with --visible-only",
                              unseen_mm2, 100 * unseen, a.arena.file));
    }
    arena->coverable = arena->coverable.Intersection(view);
  }
  Result<ArenaRaster> raster = DrawArena(*arena, a.mm_per_px);
  if (!raster) return Fail(kExitBadInput, raster.error().ToString());
  const double tol = a.arena.arc_tolerance_mm;
  const cv::Mat path_counts = PathComposite(path, *footprint, raster->raster);
  if (appearance_error) return Fail(kExitBadInput, appearance_error->ToString());
  Result<cv::Mat> appearance = appearance_acc.Composite(*floor, raster->raster);
  if (!appearance) return Fail(kExitBadInput, appearance.error().ToString());
  const RealRunMetrics by_path =
      ComputeRealRunMetrics(*arena, SweptRegion(path, *footprint, tol), length, a.dx_mm);
  const RealRunMetrics by_appearance =
      ComputeRealRunMetricsFromImage(*arena, *raster, *appearance, length, a.dx_mm);
  const double iou = MaskIoU(path_counts > 0, *appearance, raster->coverable);
  // Intervals by resampling every error source (evaluation/intervals.h).
  RunForIntervals run{image_path,
                      *floor,
                      a.height_mm,
                      *footprint,
                      a.dx_mm,
                      max_gap,
                      by_path.metrics.coverage,
                      by_path.metrics.l};
  IntervalOptions io;
  io.resamples = a.resamples;
  io.min_track_sigma_px = a.min_track_sigma_px;
  io.height_sigma_mm = a.height_sigma_mm;
  io.arc_tolerance_mm = std::max(tol, 0.01);
  if (std::string why; !io.IsValid(&why)) return Fail(kExitBadInput, why);
  const MetricIntervals intervals = ResampleIntervals(*arena, run, io);
  // Images: each composite, and where they disagree (green both, blue path only,
  // red appearance only).
  cv::imwrite((fs::path(a.out) / "path_composite.png").string(),
              ShadeComposite(path_counts, *raster));
  cv::imwrite((fs::path(a.out) / "appearance_composite.png").string(),
              ShadeComposite(*appearance, *raster));
  cv::Mat dis(path_counts.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  for (int y = 0; y < dis.rows; ++y) {
    for (int x = 0; x < dis.cols; ++x) {
      const bool p = path_counts.at<std::uint16_t>(y, x) > 0,
                 q = appearance->at<uchar>(y, x) > 0;
      if (!raster->free.at<uchar>(y, x))
        dis.at<cv::Vec3b>(y, x) = {0, 0, 0};
      else if (p && q)
        dis.at<cv::Vec3b>(y, x) = {120, 200, 120};
      else if (p)
        dis.at<cv::Vec3b>(y, x) = {220, 120, 40};
      else if (q)
        dis.at<cv::Vec3b>(y, x) = {40, 40, 220};
    }
  }
  cv::imwrite((fs::path(a.out) / "disagreement.png").string(), dis);
  auto opt = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  nlohmann::json j;
  j["video"] = a.video;
  j["C"] = by_path.metrics.coverage;
  j["L0"] = opt(by_path.metrics.l0);
  j["L"] = opt(by_path.metrics.l);
  j["C_interval"] = {intervals.c.lo, intervals.c.hi};
  j["L_interval"] = intervals.l
                        ? nlohmann::json::array({intervals.l->lo, intervals.l->hi})
                        : nlohmann::json(nullptr);
  j["resamples"] = a.resamples;
  j["path_length_mm"] = length;
  j["minimal_path_mm"] = by_path.metrics.minimal_path_length;
  j["covered_mm2"] = by_path.covered_mm2;
  j["coverable_mm2"] = by_path.coverable_mm2;
  j["coverable_unseen_mm2"] = unseen_mm2;
  j["coverable_unseen_fraction"] = unseen;
  j["visible_only"] = a.visible_only && unseen_mm2 > 0;
  j["composites"] = {
      {"path", {{"C", by_path.metrics.coverage}}},
      {"appearance",
       {{"C", by_appearance.metrics.coverage}, {"L", opt(by_appearance.metrics.l)}}},
      {"iou", iou}};
  if (trial) {
    // Checked once the path is written (path.csv): nothing computed is lost.
    if (Status same = CheckSameRun(trial->encoder_path_mm, trial->odometry_mm, a.log,
                                   path, length, a.video);
        !same) {
      return Fail(kExitBadInput, same.error().ToString());
    }
  }
  if (trial) {
    // ||Pa|| both ways: the video's (used for L, as for every run) and the encoders'.
    j["encoder_path_mm"] = trial->encoder_path_mm;
    j["path_difference_mm"] = trial->encoder_path_mm - length;
    j["L_encoder"] = opt(ComputePathMetrics(by_path.covered_mm2, by_path.coverable_mm2,
                                            trial->encoder_path_mm,
                                            by_path.metrics.minimal_path_length)
                             .l);
    j["log_partial"] = trial->partial;
  }
  j["frames"] = track->frames;
  j["tracked"] = track->tracked;
  j["lost"] = track->lost;
  if (track->damage) j["damage"] = *track->damage;
  {
    std::ofstream out(fs::path(a.out) / "metrics.json");
    out << j.dump(2) << "\n";
  }
  {
    std::ofstream html(fs::path(a.out) / "report.html");
    html << "<!doctype html><meta charset=utf-8><title>topocover evaluation</title>"
         << "<style>body{font-family:sans-serif;margin:2em}td,th{padding:4px "
            "10px;text-align:left}"
         << "img{max-width:45%;margin:4px;border:1px solid #ccc}</style>"
         << "<h1>Evaluation of " << a.video << "</h1><table>"
         << fmt::format("<tr><th>C (path composite)</th><td>{:.2f}%</td></tr>",
                        100 * by_path.metrics.coverage)
         << fmt::format("<tr><th>C (appearance composite)</th><td>{:.2f}%</td></tr>",
                        100 * by_appearance.metrics.coverage)
         << fmt::format("<tr><th>IoU of the composites</th><td>{:.3f}</td></tr>", iou)
         << fmt::format(
                "<tr><th>L0</th><td>{}</td></tr>",
                by_path.metrics.l0 ? fmt::format("{:.3f}", *by_path.metrics.l0) : "n/a")
         << fmt::format(
                "<tr><th>L</th><td>{}</td></tr>",
                by_path.metrics.l ? fmt::format("{:.3f}", *by_path.metrics.l) : "n/a")
         << fmt::format("<tr><th>path length</th><td>{:.1f} mm</td></tr>", length)
         << fmt::format(
                "<tr><th>minimal path (strips of {:.0f} mm)</th><td>{:.1f} mm</td></tr>",
                a.dx_mm, by_path.metrics.minimal_path_length)
         << (trial ? fmt::format("<tr><th>encoder path (trial log)</th><td>{:.1f} mm "
                                 "({:+.1f} mm against the video's)</td></tr>",
                                 trial->encoder_path_mm, trial->encoder_path_mm - length)
                   : std::string())
         << fmt::format("<tr><th>frames tracked</th><td>{} of {}</td></tr>",
                        track->tracked, track->frames)
         << "</table><p><img src=path_composite.png alt='path composite'>"
         << "<img src=appearance_composite.png alt='appearance composite'>"
         << "<img src=disagreement.png alt='disagreement: green both, blue path only, "
            "red appearance only'></p>\n";
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print(
        "topocover evaluate: C {:.2f}% (appearance {:.2f}%, IoU {:.3f}), L {}, path "
        "{:.0f} mm\n",
        100 * by_path.metrics.coverage, 100 * by_appearance.metrics.coverage, iou,
        by_path.metrics.l ? fmt::format("{:.3f}", *by_path.metrics.l) : "n/a", length);
    fmt::print("  report: {}\n", (fs::path(a.out) / "report.html").string());
  }
  if (track->damage) return Fail(kExitFailure, *track->damage);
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
  cmd->add_flag("--visible-only", a->visible_only,
                "Measure only the coverable floor in the camera's view (reports the "
                "fraction left out) instead of refusing");
  cmd->add_option("--background", a->background,
                  "Background image (default: median of frames)");
  cmd->add_option("--robot-diameter-mm", a->diameter_mm,
                  "The robot's diameter on the floor")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--robot-height-mm", a->height_mm,
                  "Height of the robot's top above the floor: pixels are projected onto "
                  "that plane")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  AddFootprintFlags(cmd, &a->footprint);
  cmd->add_option("--dx-mm", a->dx_mm, "Inter-strip distance of ||Pm||")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mm-per-px", a->mm_per_px,
                  "Resolution of the composites' pictures and of the appearance "
                  "composite")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-gap", a->max_gap_s, "Bridge tracking losses up to this long, s")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--resamples", a->resamples, "Resamples for the C and L intervals")
      ->capture_default_str()
      ->check(CLI::Range(10, 1000));
  cmd->add_option("--min-track-sigma-px", a->min_track_sigma_px,
                  "The intervals move each frame by its fit's standard error, at least "
                  "this (px)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--robot-height-sigma-mm", a->height_sigma_mm,
                  "The robot height's uncertainty for the intervals (1 sigma, mm)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option(
      "--log", a->log,
      "The trial's topocover khepera log: its encoder path is reported beside "
      "the video's");
  cmd->add_option("--out", a->out, "Folder for the report")->required();
  cmd->add_flag("--json", a->json, "Print metrics.json");
  return [a]() { return RunEvaluate(*a); };
}

}  // namespace topocover::cli
