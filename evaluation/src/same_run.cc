#include "topocover/evaluation/same_run.h"

#include "topocover/evaluation/path_shape.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace topocover {

bool SameRunOptions::IsValid(std::string* error) const {
  if (!(length_tolerance > 0 && length_tolerance < 1e6) ||
      !(shape_tolerance_mm > 0 && shape_tolerance_mm < 1e9) ||
      !(composite_tolerance_mm >= 0 && composite_tolerance_mm < 1e9) ||
      !(min_composite_agreement >= 0 && min_composite_agreement <= 1)) {
    if (error) *error = "the same-run tolerances must be positive, the agreement 0 to 1";
    return false;
  }
  return true;
}

namespace {

// Of `mask`'s set pixels, the fraction within `radius_px` of `other`'s.
double FractionNear(const cv::Mat& mask, const cv::Mat& other, int radius_px) {
  const int n = cv::countNonZero(mask);
  if (n == 0) return 1.0;
  cv::Mat near = other != 0;
  if (radius_px > 0) {
    cv::dilate(near, near,
               cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                         cv::Size(2 * radius_px + 1, 2 * radius_px + 1)));
  }
  return static_cast<double>(cv::countNonZero(near & (mask != 0))) / n;
}

}  // namespace

Result<CompositeAgreement> CheckSameRunComposite(const cv::Mat& log_sweep,
                                                 const cv::Mat& covered, double mm_per_px,
                                                 const std::string& log_path,
                                                 const std::string& composite_source,
                                                 const SameRunOptions& options) {
  if (std::string why; !options.IsValid(&why)) return Error{why, log_path};
  if (log_sweep.size() != covered.size() || log_sweep.type() != CV_8U ||
      covered.type() != CV_8U || !(mm_per_px > 0)) {
    return Error{"the log's sweep and the composite must be masks on one raster",
                 log_path};
  }
  const int radius_px =
      static_cast<int>(std::lround(options.composite_tolerance_mm / mm_per_px));
  CompositeAgreement a;
  a.sweep_on_composite = FractionNear(log_sweep, covered, radius_px);
  a.composite_on_sweep = FractionNear(covered, log_sweep, radius_px);
  const double worst = std::min(a.sweep_on_composite, a.composite_on_sweep);
  if (worst < options.min_composite_agreement) {
    return Error{
        fmt::format("the trial log's odometry, placed at the arena's start pose, "
                    "and {} do not cover the same floor: {:.0f}% of the log's "
                    "sweep lies within {:.0f} mm of the composite's covered "
                    "floor and {:.0f}% of that within {:.0f} mm of the sweep "
                    "(at least {:.0f}% each): the log seems to be from another "
                    "run",
                    composite_source, 100 * a.sweep_on_composite,
                    options.composite_tolerance_mm, 100 * a.composite_on_sweep,
                    options.composite_tolerance_mm,
                    100 * options.min_composite_agreement),
        log_path};
  }
  return a;
}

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
