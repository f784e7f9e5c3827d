// A coverage trial's video in, its C and L out: the pipeline of `topocover
// evaluate` as one call. The robot is tracked in the video (vision/track_video.h),
// its path put on the floor, both composites built (the path's footprint swept; the
// robot's appearance segmented, gated by the track), C and L computed with
// intervals over every error source, and everything written to a folder as it is
// computed (path.csv first, so a failure later loses nothing):
//   path.csv, path_composite.png, appearance_composite.png, disagreement.png (green
//   both, blue path only, red appearance only), heat_map.png (the passes over each
//   pixel of the floor), metrics.json, report.html.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/core/coverage_timeline.h"
#include "topocover/core/error.h"
#include "topocover/evaluation/appearance_composite.h"
#include "topocover/evaluation/arena_floor.h"
#include "topocover/evaluation/intervals.h"
#include "topocover/evaluation/path_turns.h"
#include "topocover/evaluation/real_metrics.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct TrialEvaluationOptions {
  std::string background;  // the background image; empty: the median of frames
  double robot_diameter_mm = 55.0;
  double robot_height_mm = 0.0;  // of its top: pixels are projected onto that plane
  double dx_mm = 55.0;           // the inter-strip distance of ||Pm||
  double mm_per_px = 2.0;        // the composites' resolution
  double max_gap_s = 3.0;        // tracking losses up to this long are bridged
  // Measure only the coverable floor in the camera's view instead of refusing.
  bool visible_only = false;
  IntervalOptions intervals;     // its arc tolerance at least 0.01 mm
  PathTurnsOptions turns;        // how the path's turns are counted
  AppearanceOptions appearance;  // the robot's segmentation for that composite

  bool IsValid(std::string* error) const;
};

// What the trial's log says, when there is one (khepera::TrialLogSummary's).
struct TrialLogFacts {
  std::string path;
  double encoder_path_mm = 0.0;
  std::vector<Point2d> odometry_mm;
  bool partial = false;
};

struct TrialEvaluation {
  std::string video;
  long long frames = 0, tracked = 0, lost = 0;
  // The video ended before its stated length: the frames up to there were used.
  std::optional<std::string> damage;
  double path_length_mm = 0.0;
  RealRunMetrics by_path, by_appearance;
  double iou = 0.0;  // of the two composites, over the coverable floor
  MetricIntervals intervals;
  // Over the course of the trial (floor_timeline.h): t in the video's seconds, on the
  // composites' raster.
  RunCoverage coverage;
  PathTurns turns;
  // Per frame: its time (s), the tracker's confidence and whether it was lost.
  struct FrameQuality {
    double t_s = 0.0;
    double confidence = 0.0;
    bool lost = true;
  };
  std::vector<FrameQuality> track_quality;
  double coverable_unseen_mm2 = 0.0, coverable_unseen_fraction = 0.0;
  bool visible_only = false;  // the coverable floor was cut to the camera's view
  std::optional<TrialLogFacts> log;
  // What was evaluated with what: the files and the options (metrics.json's
  // "inputs"), so that a result can be cited.
  nlohmann::json inputs;

  // metrics.json.
  nlohmann::json ToJson() const;
  // A line for the terminal.
  std::string BriefReport() const;
};

struct TrialInputs {
  std::string video;  // the trial's overhead video
  FloorCalibration floor;
  std::string floor_file;   // where `floor` came from (listed in the report)
  std::string camera_file;  // intrinsics that replaced the floor file's, if any
  std::string arena_file;   // where `arena` came from, for errors
  ArenaFloor arena;         // its coverable floor for this robot
  Footprint footprint;      // what the robot sweeps
  std::optional<TrialLogFacts> log;
};

// Evaluates the trial, writing the files above into `out_dir` (created). Errors name
// the input at fault, and in Error::option the option (by its name in
// TrialEvaluationOptions) that would change the outcome; the files written up to the
// error stay.
Result<TrialEvaluation> EvaluateTrial(TrialInputs inputs,
                                      const TrialEvaluationOptions& options,
                                      const std::string& out_dir);

}  // namespace topocover
