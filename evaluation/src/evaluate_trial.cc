#include "topocover/evaluation/evaluate_trial.h"

#include "topocover/core/json_text.h"
#include "topocover/core/text_file.h"
#include "topocover/core/version.h"
#include "topocover/evaluation/appearance_composite.h"
#include "topocover/evaluation/camera_view.h"
#include "topocover/evaluation/floor_timeline.h"
#include "topocover/evaluation/image_path.h"
#include "topocover/evaluation/same_run.h"
#include "topocover/evaluation/swept_region.h"
#include "topocover/vision/image_file.h"
#include "topocover/vision/track_report.h"
#include "topocover/vision/track_video.h"

#include "evaluation_report.h"
#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace topocover {
namespace {

namespace fs = std::filesystem;

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string Fixed3(const std::optional<double>& v) {
  return v ? fmt::format("{:.3f}", *v) : std::string("n/a");
}

// Where the composites disagree: green both, blue path only, red appearance only,
// black off the free floor.
cv::Mat Disagreement(const cv::Mat& path_counts, const cv::Mat& appearance,
                     const ArenaRaster& raster) {
  const cv::Mat p = path_counts > 0, q = appearance > 0;
  cv::Mat dis(path_counts.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  dis.setTo(cv::Scalar(120, 200, 120), p & q);
  dis.setTo(cv::Scalar(220, 120, 40), p & ~q);
  dis.setTo(cv::Scalar(40, 40, 220), q & ~p);
  dis.setTo(cv::Scalar(0, 0, 0), raster.free == 0);
  return dis;
}

// The frame with the free floor's outline (the walls' surfaces) in yellow, the edge
// of the coverable floor in light blue, and the tracked path.
cv::Mat FrameOverlay(const cv::Mat& grey, const FloorCalibration& floor,
                     const ArenaFloor& arena, const TrackVideoResult& track) {
  if (grey.empty()) return {};
  cv::Mat canvas;
  cv::cvtColor(grey, canvas, cv::COLOR_GRAY2BGR);
  auto draw = [&](const FloorRegion& region, const cv::Scalar& colour, int thickness) {
    for (const FloorPolygon& poly : region.Polygons()) {
      std::vector<std::vector<cv::Point>> rings;
      for (const std::vector<Point2d>* ring = &poly.outer; ring;) {
        std::vector<cv::Point> pts;
        for (const Point2d& p : *ring) {
          const Point2d px = FloorToImage(floor, p);
          if (std::isfinite(px.x) && std::isfinite(px.y))
            pts.emplace_back(static_cast<int>(std::lround(px.x * 4)),
                             static_cast<int>(std::lround(px.y * 4)));
        }
        rings.push_back(std::move(pts));
        const std::size_t k = rings.size() - 1;
        ring = k < poly.holes.size() ? &poly.holes[k] : nullptr;
      }
      cv::polylines(canvas, rings, true, colour, thickness, cv::LINE_AA, 2);
    }
  };
  // Where the two edges meet (along a straight wall) the walls' line shows on top.
  draw(arena.coverable, cv::Scalar(255, 200, 0), 3);
  draw(arena.free, cv::Scalar(0, 220, 255), 1);
  DrawTrackedPath(&canvas, track.points, track.video_fps);
  return canvas;
}

// Each output written whole (a temporary file renamed over it).
Status WriteFile(const fs::path& path, const std::string& text) {
  return WriteTextFile(path.string(), text);
}

Status WriteImage(const fs::path& path, const cv::Mat& image) {
  return WriteImageFile(path.string(), image);
}

}  // namespace

bool TrialEvaluationOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(robot_diameter_mm > 0) || !std::isfinite(robot_diameter_mm))
    return fail("robot_diameter_mm must be a positive length");
  if (!(robot_height_mm >= 0) || !std::isfinite(robot_height_mm))
    return fail("robot_height_mm must not be negative");
  if (!(dx_mm > 0) || !std::isfinite(dx_mm))
    return fail("dx_mm must be a positive length");
  if (!(mm_per_px > 0) || !std::isfinite(mm_per_px))
    return fail("mm_per_px must be a positive length");
  if (!(max_gap_s >= 0) || !std::isfinite(max_gap_s))
    return fail("max_gap_s must not be negative");
  if (!appearance.IsValid(error)) return false;
  return intervals.IsValid(error);
}

nlohmann::json TrialEvaluation::ToJson() const {
  const PathMetrics& m = by_path.metrics;
  nlohmann::json j;
  j["video"] = video;
  j["C"] = m.coverage;
  j["L0"] = Optional(m.l0);
  j["L"] = Optional(m.l);
  j["C_interval"] = {intervals.c.lo, intervals.c.hi};
  j["L_interval"] = intervals.l
                        ? nlohmann::json::array({intervals.l->lo, intervals.l->hi})
                        : nlohmann::json(nullptr);
  j["resamples"] = intervals.resamples;
  j["path_length_mm"] = path_length_mm;
  j["minimal_path_mm"] = m.minimal_path_length;
  j["covered_mm2"] = by_path.covered_mm2;
  j["coverable_mm2"] = by_path.coverable_mm2;
  j["coverable_unseen_mm2"] = coverable_unseen_mm2;
  j["coverable_unseen_fraction"] = coverable_unseen_fraction;
  j["visible_only"] = visible_only;
  j["composites"] = {
      {"path", {{"C", m.coverage}}},
      {"appearance",
       {{"C", by_appearance.metrics.coverage}, {"L", Optional(by_appearance.metrics.l)}}},
      {"iou", iou}};
  if (log) {
    // ||Pa|| both ways: the video's (used for L, as for every run) and the encoders'.
    j["encoder_path_mm"] = log->encoder_path_mm;
    j["path_difference_mm"] = log->encoder_path_mm - path_length_mm;
    j["L_encoder"] =
        Optional(ComputePathMetrics(by_path.covered_mm2, by_path.coverable_mm2,
                                    log->encoder_path_mm, m.minimal_path_length)
                     .l);
    j["log_partial"] = log->partial;
  }
  j.update(CoverageJson(coverage, "_mm"));  // over the course of the trial
  j["turns"] = turns.turns;
  j["rotation_rad"] = turns.rotation_rad;
  j["strips"] = turns.strips;
  j["frames"] = frames;
  j["tracked"] = tracked;
  j["lost"] = lost;
  if (damage) j["damage"] = *damage;
  j["inputs"] = inputs;
  j["suite_version"] = std::string(kSuiteVersion);
  return j;
}

std::string TrialEvaluation::BriefReport() const {
  return fmt::format("C {:.2f}% (appearance {:.2f}%, IoU {:.3f}), L {}, path {:.0f} mm",
                     100 * by_path.metrics.coverage, 100 * by_appearance.metrics.coverage,
                     iou, Fixed3(by_path.metrics.l), path_length_mm);
}

Result<TrialEvaluation> EvaluateTrial(TrialInputs inputs,
                                      const TrialEvaluationOptions& options,
                                      const std::string& out_dir) {
  const std::string& video = inputs.video;
  const FloorCalibration& floor = inputs.floor;
  ArenaFloor& arena = inputs.arena;
  const Footprint& footprint = inputs.footprint;
  const std::optional<TrialLogFacts>& log = inputs.log;
  if (std::string why; !options.IsValid(&why)) return Error{why, "evaluation options"};
  // The raster is checked now and drawn once the coverable floor is settled.
  if (Result<RectifyOptions> r = ArenaRasterOptions(arena, options.mm_per_px); !r)
    return r.error();
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) return Error{"cannot create: " + ec.message(), out_dir};
  const fs::path out(out_dir);
  const double diameter = options.robot_diameter_mm, height = options.robot_height_mm;
  TrackVideoOptions o;
  o.tracker.robot_diameter_mm = diameter;
  o.tracker.robot_height_mm = height;
  o.background_path = options.background;
  // The appearance composite from the tracking pass's frames (one decode), gated by
  // the track: the foreground region at the tracked robot, nothing where it was lost
  // (an occluder, a shadow or a person's arm elsewhere is not counted).
  AppearanceAccumulator appearance_acc(options.appearance);
  std::optional<Error> appearance_error;
  cv::Mat shown_frame;  // a frame with the robot in view, for the report
  o.on_frame = [&](const TrackFrame& frame, const TrackPoint& p) {
    if (appearance_error || p.lost || !p.floor_mm) return;
    if (shown_frame.empty() || p.frame % 30 == 0) frame.grey.copyTo(shown_frame);
    const double radius = ImageRadius(floor, *p.floor_mm, diameter, height);
    if (Status s = appearance_acc.AddTracked(frame, {p.u_px, p.v_px}, radius); !s) {
      appearance_error = Error{s.error().message, video};
    }
  };
  Result<TrackVideoResult> track = TrackVideo(video, &floor, o);
  if (!track) return track.error();
  if (Status s = WritePathCsv((out / "path.csv").string(), track->points); !s)
    return s.error();
  // Nothing tracked is not a coverage of 0: the video, its calibration or the robot's
  // size is wrong (path.csv, written above, shows every frame lost).
  if (track->tracked == 0) {
    return Error{fmt::format("the robot was not found in any of its {} frames (is it the "
                             "trial's video, with its floor calibration and the robot's "
                             "diameter and height?)",
                             track->frames),
                 video};
  }
  TrialEvaluation e;
  e.video = video;
  e.frames = track->frames;
  e.tracked = track->tracked;
  e.lost = track->lost;
  e.damage = track->damage;
  e.log = log;
  e.inputs = {{"video", video},
              {"floor", inputs.floor_file},
              {"arena", inputs.arena_file},
              {"robot_diameter_mm", diameter},
              {"robot_height_mm", height},
              {"footprint", footprint.shape == Footprint::Shape::kDisc
                                ? fmt::format("disc {:g} mm", footprint.diameter_mm)
                                : fmt::format("rectangle {:g} x {:g} mm",
                                              footprint.width_mm, footprint.length_mm)},
              {"dx_mm", options.dx_mm},
              {"mm_per_px", options.mm_per_px},
              {"max_gap_s", options.max_gap_s},
              {"resamples", options.intervals.resamples},
              {"resample_mm_per_px", options.intervals.raster_mm_per_px},
              {"appearance_chroma_threshold", options.appearance.chroma_threshold},
              {"visible_only", options.visible_only}};
  if (!inputs.camera_file.empty()) e.inputs["camera"] = inputs.camera_file;
  if (!options.background.empty()) e.inputs["background"] = options.background;
  if (log) e.inputs["log"] = log->path;
  e.track_quality.reserve(track->points.size());
  for (const TrackPoint& p : track->points)
    e.track_quality.push_back({p.t_s, p.confidence, p.lost});
  // Short losses (an occlusion, a few missed frames) are bridged by a straight line:
  // the robot went on moving; longer ones stay gaps.
  const auto max_gap = static_cast<std::size_t>(
      std::lround(options.max_gap_s * std::max(1.0, track->video_fps)));
  std::vector<ImagePathPoint> image_path;
  image_path.reserve(track->points.size());
  for (const TrackPoint& p : track->points) {
    image_path.push_back(
        {p.lost ? std::nullopt : std::optional<Point2d>({p.u_px, p.v_px}), p.sigma_px});
  }
  const std::vector<std::optional<Point2d>> path =
      FloorPath(image_path, floor, height, max_gap);
  e.path_length_mm = PathLength(path);
  // C counts the floor the body can reach from where the robot was first seen (the
  // whole arena when that position does not fit: the coverable area is then an
  // upper bound).
  for (const std::optional<Point2d>& p : path) {
    if (p) {
      RestrictToReachable(&arena, *p);
      break;
    }
  }
  // The coverable floor must be in the camera's view, or be cut to it on request.
  const FloorRegion view = CameraView(floor);
  const double coverable_mm2 = arena.coverable.AreaMm2();
  e.coverable_unseen_mm2 = arena.coverable.Difference(view).AreaMm2();
  e.coverable_unseen_fraction =
      coverable_mm2 > 0 ? e.coverable_unseen_mm2 / coverable_mm2 : 0;
  if (e.coverable_unseen_mm2 > 1e-6 * coverable_mm2) {
    if (!options.visible_only) {
      return Error{
          fmt::format("{:.0f} mm^2 ({:.2f}%) of the coverable floor lies outside "
                      "the camera's view; check the arena's origin, or measure "
                      "only the part in view",
                      e.coverable_unseen_mm2, 100 * e.coverable_unseen_fraction),
          inputs.arena_file, 0, 0, "visible_only"};
    }
    arena.coverable = arena.coverable.Intersection(view);
    e.visible_only = true;
  }
  Result<ArenaRaster> raster = DrawArena(arena, options.mm_per_px);
  if (!raster) return raster.error();
  const double tol = options.intervals.arc_tolerance_mm;
  const cv::Mat path_counts = PathComposite(path, footprint, raster->raster);
  if (appearance_error) return *appearance_error;
  Result<cv::Mat> appearance = appearance_acc.Composite(floor, raster->raster, height);
  if (!appearance) return appearance.error();
  e.by_path = ComputeRealRunMetrics(arena, SweptRegion(path, footprint, tol),
                                    e.path_length_mm, options.dx_mm);
  e.by_appearance = ComputeRealRunMetricsFromImage(arena, *raster, *appearance,
                                                   e.path_length_mm, options.dx_mm);
  e.iou = MaskIoU(path_counts > 0, *appearance, raster->coverable);
  std::vector<double> times;
  times.reserve(track->points.size());
  for (const TrackPoint& p : track->points) times.push_back(p.t_s);
  cv::Mat heat;
  // C(t) on the raster, ending at the exact C.
  Result<RunCoverage> coverage =
      FloorCoverage(path, times, footprint.diameter_mm, *raster, &heat);
  if (!coverage) return coverage.error();
  e.coverage = ScaledTo(std::move(*coverage), e.by_path.metrics.coverage);
  e.turns = CountTurns(path, options.turns);
  // Intervals by resampling every error source (intervals.h).
  const RunForIntervals run{image_path,
                            floor,
                            height,
                            footprint,
                            options.dx_mm,
                            max_gap,
                            e.by_path.metrics.coverage,
                            e.by_path.metrics.l};
  e.intervals = ResampleIntervals(arena, run, options.intervals);
  EvaluationImages images;
  images.path_composite = ShadeComposite(path_counts, *raster);
  images.appearance_composite = ShadeComposite(*appearance, *raster);
  images.disagreement = Disagreement(path_counts, *appearance, *raster);
  images.heat_map = HeatMapImage(heat, *raster);
  for (const auto& [name, image] :
       {std::pair{"path_composite.png", images.path_composite},
        {"appearance_composite.png", images.appearance_composite},
        {"disagreement.png", images.disagreement},
        {"heat_map.png", images.heat_map}}) {
    if (Status s = WriteImage(out / name, image); !s) return s.error();
  }
  const nlohmann::json metrics = e.ToJson();
  if (Status s = WriteFile(out / "metrics.json", JsonText(metrics, 2) + "\n"); !s)
    return s.error();
  // The report's copies of the composites carry a scale bar (the files stay pictures
  // of the floor alone: `topocover metrics --composite` reads them).
  for (cv::Mat* image :
       {&images.path_composite, &images.appearance_composite, &images.disagreement}) {
    DrawScaleBar(image, options.mm_per_px);
  }
  images.frame_overlay = FrameOverlay(shown_frame, floor, arena, *track);
  if (Status s = WriteFile(out / "report.html", EvaluationReportHtml(e, metrics, images));
      !s) {
    return s.error();
  }
  // A log from another run is an error, once everything above is written.
  if (log) {
    if (Status same = CheckSameRun(log->encoder_path_mm, log->odometry_mm, log->path,
                                   path, e.path_length_mm, video);
        !same) {
      return same.error();
    }
  }
  return e;
}

}  // namespace topocover
