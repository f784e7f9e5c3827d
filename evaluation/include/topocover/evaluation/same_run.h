// Whether a trial log and a path measured on the floor (from a video or a truth)
// are of the same run.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct SameRunOptions {
  // The encoder path and the floor path may differ by this fraction (wheel slip
  // makes encoders count more, never 25% more in a trial that did not fail).
  double length_tolerance = 0.25;
  // The log's odometry, aligned onto the floor path (docs/evaluation.md), within
  // this RMS of it.
  double shape_tolerance_mm = 40.0;
};

// An error, naming `log_path`, when they are not: `encoder_path_mm` and
// `odometry_mm` (may be empty: then the shape is not compared) are the log's;
// `floor_path` (lost frames as nullopt) and `floor_path_mm` are from
// `floor_source`.
Status CheckSameRun(double encoder_path_mm, const std::vector<Point2d>& odometry_mm,
                    const std::string& log_path,
                    const std::vector<std::optional<Point2d>>& floor_path,
                    double floor_path_mm, const std::string& floor_source,
                    const SameRunOptions& options = {});

}  // namespace topocover
