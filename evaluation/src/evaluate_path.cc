#include "topocover/evaluation/evaluate_path.h"

#include "topocover/evaluation/floor_timeline.h"
#include "topocover/evaluation/same_run.h"
#include "topocover/evaluation/swept_region.h"
#include "topocover/vision/renderer.h"

#include "evaluation_report.h"
#include <fmt/core.h>

#include <cmath>

namespace topocover {
namespace {

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

Result<PathRunInputs> TruthRunInputs(const std::string& truth_csv) {
  Result<std::vector<TruthPose>> truth = LoadTruthCsv(truth_csv);
  if (!truth) return truth.error();
  PathRunInputs in;
  in.path_source = truth_csv;
  in.path_kind = "truth";
  for (const TruthPose& p : *truth) {
    in.path_mm.push_back(Point2d{p.x_mm, p.y_mm});
    in.times_s.push_back(p.t_s);
  }
  return in;
}

bool PathRunOptions::IsValid(std::string* error) const {
  if (!footprint.IsValid(error)) return false;
  if (!(dx_mm > 0) || !std::isfinite(dx_mm)) {
    if (error) *error = "the strips' spacing must be a positive length";
    return false;
  }
  if (!(mm_per_px > 0) || !std::isfinite(mm_per_px)) {
    if (error) *error = "the raster's resolution must be a positive length per pixel";
    return false;
  }
  return turns.IsValid(error) && same_run.IsValid(error);
}

Result<PathRunEvaluation> EvaluatePathRun(ArenaFloor floor,
                                          const std::string& arena_source,
                                          const PathRunInputs& in,
                                          const PathRunOptions& o) {
  if (std::string why; !o.IsValid(&why)) return Error{why, ""};
  std::vector<std::optional<Point2d>> path = in.path_mm;
  if (path.empty() && floor.arena.start)
    path.push_back(Point2d{floor.arena.start->x, floor.arena.start->y});
  // C counts the floor the body can reach from where the robot was first seen.
  for (const std::optional<Point2d>& p : path) {
    if (!p) continue;
    if (!RestrictToReachable(&floor, *p)) {
      return Error{fmt::format("the path's first position ({:.0f}, {:.0f}) mm is not "
                               "where the robot fits in the arena {}; check the arena's "
                               "origin",
                               p->x, p->y, arena_source),
                   in.path_source};
    }
    break;
  }
  double length = 0;
  int outside = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k]) continue;
    const Point2d& p = *path[k];
    if (p.x < floor.arena.min_mm.x || p.y < floor.arena.min_mm.y ||
        p.x > floor.arena.max_mm.x || p.y > floor.arena.max_mm.y) {
      ++outside;
    }
    if (k > 0 && path[k - 1]) length += Distance(*path[k - 1], p);
  }
  if (!path.empty() && outside > static_cast<int>(path.size()) / 10) {
    return Error{fmt::format("{} of {} positions lie outside the arena {} (does its "
                             "origin match the floor calibration?)",
                             outside, path.size(), arena_source),
                 in.path_source};
  }
  // The arena's raster, for a composite given or the pictures drawn.
  std::optional<ArenaRaster> raster;
  if (in.composite || o.pictures) {
    Result<ArenaRaster> drawn = DrawArena(floor, o.mm_per_px);
    if (!drawn) return drawn.error();
    raster = std::move(*drawn);
  }
  cv::Mat image;  // the covered floor as a picture (and C's source with a composite)
  if (in.composite) {
    const cv::Mat& img = *in.composite;
    if (img.size() != raster->free.size()) {
      return Error{fmt::format("the composite is {} x {} px but the arena's raster at "
                               "{} mm/px is {} x {}",
                               img.cols, img.rows, o.mm_per_px, raster->free.cols,
                               raster->free.rows),
                   in.composite_source};
    }
    image = img < 250;
  } else if (raster) {
    image = PathComposite(path, o.footprint, raster->raster);
  }
  PathRunEvaluation e;
  if (in.encoders && path.size() > 1) {
    if (Status same =
            CheckSameRun(in.encoders->encoder_path_mm, in.encoders->odometry_mm,
                         in.encoders->source, path, length, in.path_source, o.same_run);
        !same) {
      return same.error();
    }
    e.log_check = "path";
  } else if (in.encoders && in.composite) {
    if (!floor.arena.start) {
      e.log_check = "not checked: the arena names no start pose to place its odometry at";
    } else if (in.encoders->odometry_mm.empty()) {
      e.log_check = "not checked: the log has no odometry";
    } else {
      std::vector<std::optional<Point2d>> placed;
      for (const Point2d& p : in.encoders->odometry_mm)
        placed.emplace_back(FromFrame(*floor.arena.start, p));
      const cv::Mat sweep = PathComposite(placed, o.footprint, raster->raster) > 0;
      Result<CompositeAgreement> same = CheckSameRunComposite(
          sweep & raster->coverable, image & raster->coverable, o.mm_per_px,
          in.encoders->source, in.composite_source, o.same_run);
      if (!same) return same.error();
      e.log_check = "composite";
      e.log_agreement = *same;
    }
  }
  // ||Pa||: the trial's encoders when its log is given, else the path's length.
  e.path_length_mm = in.encoders ? in.encoders->encoder_path_mm : length;
  e.floor_path_mm = length;
  e.path_source = in.encoders ? "encoders" : in.path_kind;
  e.coverage_source = in.composite ? "composite" : in.path_kind;
  e.encoders = in.encoders;
  e.dx_mm = o.dx_mm;
  if (in.composite) {
    e.metrics =
        ComputeRealRunMetricsFromImage(floor, *raster, image, e.path_length_mm, o.dx_mm);
  } else {
    const FloorRegion swept =
        SweptRegion(path, o.footprint, floor.options.arc_tolerance_mm);
    e.metrics = ComputeRealRunMetrics(floor, swept, e.path_length_mm, o.dx_mm);
    Result<std::vector<UncoveredBand>> bands = UncoveredByEdgeDistance(floor, swept);
    if (!bands) return bands.error();
    e.uncovered_bands = std::move(bands).value();
  }
  if (raster && path.size() > 1 && !in.times_s.empty()) {
    // Over the course of the run (docs/metrics.md), C(t) ending at the exact C.
    cv::Mat passes;
    Result<RunCoverage> c =
        FloorCoverage(path, in.times_s, o.footprint.diameter_mm, *raster, &passes);
    if (!c) return c.error();
    e.heat_map = HeatMapImage(passes, *raster);
    e.coverage = ScaledTo(std::move(*c), e.metrics.metrics.coverage);
  }
  if (path.size() > 1) e.turns = CountTurns(path, o.turns);
  if (raster) e.composite = ShadeComposite(image, *raster);
  return e;
}

nlohmann::json UncoveredBandsJson(const std::vector<UncoveredBand>& bands) {
  nlohmann::json j = nlohmann::json::array();
  for (const UncoveredBand& b : bands)
    j.push_back(
        {{"from_mm", b.from_mm},
         {"to_mm", std::isfinite(b.to_mm) ? nlohmann::json(b.to_mm) : nlohmann::json()},
         {"area_mm2", b.area_mm2}});
  return j;
}

nlohmann::json PathRunEvaluation::ToJson() const {
  nlohmann::json j;
  j["C"] = metrics.metrics.coverage;
  j["L0"] = Optional(metrics.metrics.l0);
  j["L"] = Optional(metrics.metrics.l);
  j["path_length_mm"] = path_length_mm;
  j["path_source"] = path_source;
  j["coverage_source"] = coverage_source;
  if (encoders) {
    j["encoder_path_mm"] = encoders->encoder_path_mm;
    if (log_check == "path") {  // only a path has a floor length to compare
      j["floor_path_mm"] = floor_path_mm;
      j["path_difference_mm"] = encoders->encoder_path_mm - floor_path_mm;
    }
    j["log_partial"] = encoders->partial;
    j["log_check"] = log_check;
    if (log_agreement) {
      j["log_agreement"] = {{"sweep_on_composite", log_agreement->sweep_on_composite},
                            {"composite_on_sweep", log_agreement->composite_on_sweep}};
    }
  }
  j["minimal_path_mm"] = metrics.metrics.minimal_path_length;
  j["covered_mm2"] = metrics.covered_mm2;
  j["coverable_mm2"] = metrics.coverable_mm2;
  if (!uncovered_bands.empty())
    j["uncovered_by_wall_distance"] = UncoveredBandsJson(uncovered_bands);
  j["dx_mm"] = dx_mm;
  if (coverage) j.update(CoverageJson(*coverage, "_mm"));
  if (turns) {
    j["turns"] = turns->turns;
    j["rotation_rad"] = turns->rotation_rad;
    j["strips"] = turns->strips;
  }
  return j;
}

std::string PathRunEvaluation::BriefReport() const {
  const PathMetrics& m = metrics.metrics;
  std::string out =
      fmt::format("topocover metrics: C {:.2f}%  L0 {}  L {}\n", 100 * m.coverage,
                  m.l0 ? fmt::format("{:.3f}", *m.l0) : "n/a",
                  m.l ? fmt::format("{:.3f}", *m.l) : "n/a");
  out += fmt::format(
      "  path {:.1f} mm ({}), minimal path {:.1f} mm (strips of {:.0f} mm)\n",
      path_length_mm, encoders ? "encoders" : "floor path", m.minimal_path_length, dx_mm);
  if (encoders && log_check == "path") {
    out += fmt::format("  floor path {:.1f} mm: the encoders say {:+.1f} mm more\n",
                       floor_path_mm, encoders->encoder_path_mm - floor_path_mm);
  } else if (log_agreement) {
    out += fmt::format(
        "  the log's odometry sweeps the composite's floor: {:.1f}% of its sweep near "
        "the composite's cover, {:.1f}% of that near its sweep\n",
        100 * log_agreement->sweep_on_composite, 100 * log_agreement->composite_on_sweep);
  } else if (encoders) {
    out += "  the log was " + log_check + "\n";
  }
  out += fmt::format("  covered {:.0f} of {:.0f} mm^2\n", metrics.covered_mm2,
                     metrics.coverable_mm2);
  if (!uncovered_bands.empty()) {
    out += "  uncovered by distance from the walls:";
    for (const UncoveredBand& b : uncovered_bands)
      out += std::isfinite(b.to_mm)
                 ? fmt::format(" {:.0f} mm^2 at {:g} to {:g} mm,", b.area_mm2, b.from_mm,
                               b.to_mm)
                 : fmt::format(" {:.0f} mm^2 beyond {:g} mm\n", b.area_mm2, b.from_mm);
  }
  return out;
}

}  // namespace topocover
