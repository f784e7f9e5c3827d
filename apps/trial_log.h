// Reading a `topocover khepera` trial log (JSON lines, docs/khepera.md) for the
// metrics: the encoder path length ||Pa|| and how the trial ended.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace topocover::cli {

struct TrialLogSummary {
  double encoder_path_mm = 0.0;
  double duration_s = 0.0;
  std::string reason;     // why the trial ended; empty when the log has no end
  bool finished = false;  // coverage complete
  bool partial = false;   // no end record (a killed run): the path is summed from
                          // the sensor samples' odometry
  // The odometry of the sensor samples, in the robot's start frame (empty in a log
  // reduced to its start, state and end records).
  std::vector<Point2d> odometry_mm;
};

// Errors name the file and the line.
Result<TrialLogSummary> ReadTrialLog(const std::string& path);

// An error when the log is from another run than a path measured on the floor (from
// a video or a truth; lost frames as nullopt): when the log has its samples, their
// odometry, aligned onto the floor path (docs/evaluation.md), must lie within
// `shape_tolerance_mm` RMS of it; and the encoder path and the floor path must not
// differ by more than `length_tolerance` (a fraction; wheel slip makes encoders
// count more, never 25% more in a trial that did not fail).
Status CheckSameRun(const TrialLogSummary& log, const std::string& log_path,
                    const std::vector<std::optional<Point2d>>& floor_path,
                    double floor_path_mm, const std::string& floor_source,
                    double length_tolerance = 0.25, double shape_tolerance_mm = 40.0);

}  // namespace topocover::cli
