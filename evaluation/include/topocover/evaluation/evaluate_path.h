// C and L of a real run from a path over its arena (`topocover metrics`): from the
// footprint's exact sweep, or from a composite image on the arena's raster; ||Pa|| from
// the path, or from the trial's encoders (checked to be the same run).
#pragma once

#include "topocover/core/coverage_timeline.h"
#include "topocover/core/error.h"
#include "topocover/core/geometry.h"
#include "topocover/evaluation/arena_floor.h"
#include "topocover/evaluation/footprint.h"
#include "topocover/evaluation/path_turns.h"
#include "topocover/evaluation/real_metrics.h"
#include "topocover/evaluation/same_run.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace topocover {

// The trial's own account of its path (a Khepera trial log).
struct EncoderPath {
  std::string source;  // the log, for errors
  double encoder_path_mm = 0;
  std::vector<Point2d> odometry_mm;  // of the sensor samples; may be empty
  bool partial = false;              // the log has no end record
};

struct PathRunInputs {
  // The robot's floor positions (nullopt where it was lost) and their times, s; the
  // path may be empty when C comes from a composite (then the arena's start, if it
  // names one, stands for it).
  std::vector<std::optional<Point2d>> path_mm;
  std::vector<double> times_s;
  std::string path_source;  // the file, for errors
  std::string path_kind;    // "path" (the tracker's) or "truth"
  std::optional<EncoderPath> encoders;
  // A composite on the arena's raster, 8-bit grey, covered where not white.
  std::optional<cv::Mat> composite;
  std::string composite_source;
};

// A truth CSV (`topocover emulate --truth`, `render`'s: t_s, x_mm, y_mm, theta_rad,
// by column name) as a run's path: kind "truth". Errors name the file.
Result<PathRunInputs> TruthRunInputs(const std::string& truth_csv);

struct PathRunOptions {
  Footprint footprint;      // what the robot sweeps
  double dx_mm = 55.0;      // the strips' spacing in ||Pm||
  double mm_per_px = 2.0;   // the composite's raster
  PathTurnsOptions turns;   // how the path's turns are counted
  SameRunOptions same_run;  // how far a trial log may be from the run it is given with
  // The composite, the heat map and C(t) (false, with a path and no composite: C, L,
  // the bands and the turns alone; `composite` and `heat_map` stay empty).
  bool pictures = true;

  bool IsValid(std::string* error) const;
};

struct PathRunEvaluation {
  RealRunMetrics metrics;
  // The uncovered floor by distance from the walls (UncoveredByEdgeDistance), where C
  // comes from the path; empty with a composite.
  std::vector<UncoveredBand> uncovered_bands;
  double path_length_mm = 0;    // ||Pa|| used: the encoders' when given
  double floor_path_mm = 0;     // the path's own length on the floor
  std::string path_source;      // "encoders", "path" or "truth"
  std::string coverage_source;  // "composite", "path" or "truth"
  std::optional<EncoderPath> encoders;
  // With a log: how it was checked to be of this run ("path": against the path's
  // length and shape; "composite": its odometry's sweep against the composite's
  // cover, `log_agreement`; else why it could not be).
  std::string log_check;
  std::optional<CompositeAgreement> log_agreement;
  double dx_mm = 0;
  std::optional<RunCoverage> coverage;  // C(t), where the path has two positions
  std::optional<PathTurns> turns;       // where the path has two positions
  cv::Mat composite;                    // the covered floor shaded on the arena (BGR)
  // The passes over the floor and the coverable floor left uncovered (BGR, with a
  // scale bar; the evaluation report's heat map), where C(t) was computed.
  cv::Mat heat_map;

  nlohmann::json ToJson() const;  // docs/metrics.md
  std::string BriefReport() const;
};

// The bands as JSON (docs/metrics.md): [{from_mm, to_mm (null: no end), area_mm2}].
nlohmann::json UncoveredBandsJson(const std::vector<UncoveredBand>& bands);

// Errors: a path whose first position is not where the robot fits in the arena, a
// path mostly outside it, a composite of another size than the arena's raster, a
// trial log of another run (than the path, or than the composite when no path is
// given and the arena names the start pose to place the log's odometry at).
// `arena_source` names the arena in them.
Result<PathRunEvaluation> EvaluatePathRun(ArenaFloor floor,
                                          const std::string& arena_source,
                                          const PathRunInputs& inputs,
                                          const PathRunOptions& options);

}  // namespace topocover
