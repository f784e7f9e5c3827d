#include "topocover/evaluation/floor_timeline.h"

#include "topocover/calibration/rectify.h"

#include <algorithm>
#include <cmath>

namespace topocover {
namespace {

// Squared distance from p to the segment a-b.
double SegmentDistance2(const Point2d& p, const Point2d& a, const Point2d& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return ex * ex + ey * ey;
}

}  // namespace

Result<RunCoverage> FloorCoverage(const std::vector<std::optional<Point2d>>& path_mm,
                                  const std::vector<double>& t_s, double diameter_mm,
                                  const ArenaRaster& raster, cv::Mat* heat) {
  if (t_s.size() != path_mm.size()) {
    return Error{"the path has " + std::to_string(path_mm.size()) + " positions but " +
                     std::to_string(t_s.size()) + " times",
                 "floor coverage"};
  }
  const cv::Mat& coverable = raster.coverable;
  const int w = coverable.cols, h = coverable.rows;
  const RectifyOptions& o = raster.raster;
  const double r_px = 0.5 * diameter_mm / o.mm_per_px, r2 = r_px * r_px;
  // The coverable pixels a move from `a` to `b` (raster pixels) sweeps beyond the disc
  // at `a` (`from_a`: the disc at `a` too).
  std::vector<std::size_t> swept;
  auto sweep = [&](const Point2d& a, const Point2d& b, bool from_a) {
    swept.clear();
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - r_px)));
    const int x1 =
        std::min(w - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + r_px)));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - r_px)));
    const int y1 =
        std::min(h - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + r_px)));
    for (int y = y0; y <= y1; ++y) {
      const uchar* row = coverable.ptr<uchar>(y);
      for (int x = x0; x <= x1; ++x) {
        if (!row[x]) continue;
        const Point2d p{static_cast<double>(x), static_cast<double>(y)};
        if (SegmentDistance2(p, a, b) > r2) continue;
        if (!from_a && (p.x - a.x) * (p.x - a.x) + (p.y - a.y) * (p.y - a.y) <= r2)
          continue;
        swept.push_back(static_cast<std::size_t>(y) * w + x);
      }
    }
  };
  const long long coverable_px = cv::countNonZero(coverable);
  std::size_t k = 0;
  while (k < path_mm.size() && !path_mm[k]) ++k;
  if (k == path_mm.size()) {
    CoverageTimeline empty(static_cast<std::size_t>(w) * h, coverable_px, 0.0, {});
    if (heat) *heat = cv::Mat::zeros(h, w, CV_16U);
    return empty.Summary();
  }
  Point2d last = FloorToRectified(o, *path_mm[k]);
  sweep(last, last, true);
  CoverageTimeline timeline(static_cast<std::size_t>(w) * h, coverable_px, t_s[k], swept);
  bool resumed = false;
  for (++k; k < path_mm.size(); ++k) {
    if (!path_mm[k]) {
      resumed = true;
      continue;
    }
    const Point2d p = FloorToRectified(o, *path_mm[k]);
    if (resumed) {
      sweep(p, p, true);
      timeline.AddMove(t_s[k], 0.0, swept);
      resumed = false;
    } else {
      sweep(last, p, false);
      timeline.AddMove(t_s[k], std::hypot(p.x - last.x, p.y - last.y) * o.mm_per_px,
                       swept);
    }
    last = p;
  }
  if (heat) {
    *heat = cv::Mat::zeros(h, w, CV_16U);
    const std::vector<std::uint32_t>& c = timeline.counts();
    for (int y = 0; y < h; ++y) {
      auto* row = heat->ptr<std::uint16_t>(y);
      for (int x = 0; x < w; ++x)
        row[x] = static_cast<std::uint16_t>(std::min<std::uint32_t>(c[y * w + x], 65535));
    }
  }
  return timeline.Summary();
}

nlohmann::json CoverageJson(const RunCoverage& coverage,
                            const std::string& length_suffix) {
  auto optional = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  nlohmann::json j;
  j["coverage_curve"] = DecimatedCurve(coverage.curve);
  nlohmann::json to_coverable = nlohmann::json::object(),
                 to_final = nlohmann::json::object();
  for (std::size_t k = 0; k < kCoverageMilestones.size(); ++k) {
    const std::string key = std::to_string(kCoverageMilestones[k]);
    to_coverable[key] = optional(coverage.time_to_coverable[k]);
    to_final[key] = optional(coverage.time_to_final[k]);
  }
  j["time_to_coverage"] = std::move(to_coverable);
  j["time_to_final_coverage"] = std::move(to_final);
  j["productive_path" + length_suffix] = coverage.productive_path;
  j["transit_path" + length_suffix] = coverage.transit_path;
  j["overlap_ratio"] = coverage.overlap_ratio;
  return j;
}

}  // namespace topocover
