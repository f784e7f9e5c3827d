#include "topocover/evaluation/same_run.h"

#include "topocover/evaluation/path_shape.h"

#include <cmath>

namespace topocover {

Status CheckSameRun(double encoder_path_mm, const std::vector<Point2d>& odometry_mm,
                    const std::string& log_path,
                    const std::vector<std::optional<Point2d>>& floor_path,
                    double floor_path_mm, const std::string& floor_source,
                    const SameRunOptions& options) {
  const double d = encoder_path_mm - floor_path_mm;
  if (!(floor_path_mm > 0) || std::abs(d) > options.length_tolerance * floor_path_mm) {
    return Error{
        "the trial log's encoder path (" + std::to_string(std::lround(encoder_path_mm)) +
            " mm) and " + floor_source + "'s path (" +
            std::to_string(std::lround(floor_path_mm)) + " mm) differ by more than " +
            std::to_string(std::lround(100 * options.length_tolerance)) +
            "%: the log seems to be from another run",
        log_path};
  }
  if (odometry_mm.size() < 2) return OkStatus();
  std::vector<Point2d> seen;
  for (const std::optional<Point2d>& p : floor_path)
    if (p) seen.push_back(*p);
  const std::optional<double> rms = AlignedPathRms(seen, odometry_mm);
  if (rms && *rms > options.shape_tolerance_mm) {
    return Error{"the trial log's odometry and " + floor_source +
                     "'s path do not have the same shape (" +
                     std::to_string(std::lround(*rms)) +
                     " mm RMS apart once aligned, more than " +
                     std::to_string(std::lround(options.shape_tolerance_mm)) +
                     "): the log seems to be from another run",
                 log_path};
  }
  return OkStatus();
}

}  // namespace topocover
