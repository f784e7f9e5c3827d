// Reading a `topocover khepera` trial log (JSON lines, docs/khepera.md) for the
// metrics: the encoder path length ||Pa|| and how the trial ended.
#pragma once

#include "topocover/core/error.h"

#include <string>

namespace topocover::cli {

struct TrialLogSummary {
  double encoder_path_mm = 0.0;
  double duration_s = 0.0;
  std::string reason;     // why the trial ended; empty when the log has no end
  bool finished = false;  // coverage complete
  bool partial = false;   // no end record (a killed run): the path is summed from
                          // the sensor samples' odometry
};

// Errors name the file and the line.
Result<TrialLogSummary> ReadTrialLog(const std::string& path);

// An error when the log's encoder path and a path measured on the floor (from a
// video or a truth) differ by more than `tolerance` (a fraction): the log is then
// from another run. Wheel slip makes the encoders count more, never 25% more in a
// trial that did not fail.
Status CheckSameRun(const TrialLogSummary& log, const std::string& log_path,
                    double floor_path_mm, const std::string& floor_source,
                    double tolerance = 0.25);

}  // namespace topocover::cli
