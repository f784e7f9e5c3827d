// Coverage over the course of a real run (core/coverage_timeline.h on the floor): the
// coverable floor's pixels of the arena's raster, each move of the path sweeping the
// pixels its disc footprint reaches that it did not cover where the move began (the
// band it adds). t in seconds.
#pragma once

#include "topocover/core/coverage_timeline.h"
#include "topocover/core/error.h"
#include "topocover/core/geometry.h"
#include "topocover/evaluation/real_metrics.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace topocover {

// `path_mm` and `t_s` of one length, else an error (lost positions as nullopt: the move
// across a loss is not swept; the disc where the path resumes is, at no length). A pixel
// is swept when its centre is within `diameter_mm` / 2 of the move's segment. `heat`,
// when given: the passes per pixel (CV_16U on the raster). C(t) is of the raster's
// coverable pixels (a path along the raster's rows or columns can stand a constant
// fraction of a pixel off their centres: scale it to the exact C with ScaledTo).
Result<RunCoverage> FloorCoverage(const std::vector<std::optional<Point2d>>& path_mm,
                                  const std::vector<double>& t_s, double diameter_mm,
                                  const ArenaRaster& raster, cv::Mat* heat = nullptr);

// The keys a run's JSON gives them (docs/metrics.md, docs/run-json.md): coverage_curve
// (at most 1,000 [t, C] pairs), time_to_coverage, time_to_final_coverage (objects keyed
// "50", "90", "95", "99", null when never), productive_path, transit_path (each key
// with `length_suffix`: "_mm" on the floor, "" on the grid), overlap_ratio.
nlohmann::json CoverageJson(const RunCoverage& coverage,
                            const std::string& length_suffix);

}  // namespace topocover
