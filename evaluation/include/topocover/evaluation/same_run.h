// Whether a trial log and a path measured on the floor (from a video or a truth)
// are of the same run.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"

#include <opencv2/core.hpp>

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
  // Against a composite: the floor the log's odometry sweeps and the composite's
  // covered floor must each lie, for at least this fraction of their area, within
  // composite_tolerance_mm of the other (the odometry's drift, unaligned).
  double min_composite_agreement = 0.9;
  double composite_tolerance_mm = 40.0;

  bool IsValid(std::string* error) const;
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

// How a composite and a log's sweep agree: each one's fraction lying within the
// tolerance of the other.
struct CompositeAgreement {
  double sweep_on_composite = 0;  // of the log's sweep, near the composite's cover
  double composite_on_sweep = 0;  // of the composite's cover, near the log's sweep
};

// `log_sweep` (the floor the log's odometry, placed at the arena's start pose, sweeps)
// and `covered` (the composite's covered floor) are CV_8U masks, covered where
// non-zero, on one raster of `mm_per_px`, both cut to the coverable floor. An error
// naming `log_path` when they do not agree: the log is of another run than
// `composite_source`. Without covered floor in either there is nothing to compare.
Result<CompositeAgreement> CheckSameRunComposite(const cv::Mat& log_sweep,
                                                 const cv::Mat& covered, double mm_per_px,
                                                 const std::string& log_path,
                                                 const std::string& composite_source,
                                                 const SameRunOptions& options = {});

}  // namespace topocover
