#include "topocover/evaluation/real_metrics.h"

#include <fmt/core.h>
#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace topocover {
namespace {

constexpr int kShift = 8;  // sub-pixel vertices: 1/256 px

cv::Point ToPx(const RectifyOptions& r, const Point2d& p) {
  const Point2d q = FloorToRectified(r, p);
  return {cvRound(q.x), cvRound(q.y)};
}

}  // namespace

double StripMinimalPath(double coverable_mm2, double dx_mm) {
  return dx_mm > 0 ? coverable_mm2 / dx_mm : 0.0;
}

RealRunMetrics ComputeRealRunMetrics(const ArenaFloor& f, const FloorRegion& covered,
                                     double path_length_mm, double dx_mm) {
  RealRunMetrics m;
  m.coverable_mm2 = f.coverable.AreaMm2();
  m.covered_mm2 = covered.Intersection(f.coverable).AreaMm2();
  m.metrics = ComputePathMetrics(m.covered_mm2, m.coverable_mm2, path_length_mm,
                                 StripMinimalPath(m.coverable_mm2, dx_mm));
  return m;
}

cv::Mat RasteriseRegion(const FloorRegion& region, const RectifyOptions& r) {
  const int w = static_cast<int>(std::ceil((r.max_mm.x - r.min_mm.x) / r.mm_per_px));
  const int h = static_cast<int>(std::ceil((r.max_mm.y - r.min_mm.y) / r.mm_per_px));
  cv::Mat out = cv::Mat::zeros(h, w, CV_8U);
  std::vector<std::vector<cv::Point>> rings;
  auto add = [&](const std::vector<Point2d>& ring) {
    std::vector<cv::Point> pts;
    pts.reserve(ring.size());
    for (const Point2d& p : ring) {
      const Point2d q = FloorToRectified(r, p);
      pts.emplace_back(cvRound(q.x * (1 << kShift)), cvRound(q.y * (1 << kShift)));
    }
    rings.push_back(std::move(pts));
  };
  // Half a pixel in: the fill includes the pixels its outline touches, so that a
  // pixel is set when its centre is inside.
  const FloorRegion inner = region.Buffer(-0.5 * r.mm_per_px, 0.01 * r.mm_per_px);
  for (const FloorPolygon& p : inner.Polygons()) {
    add(p.outer);
    for (const auto& hole : p.holes) add(hole);
  }
  // One call: a hole's ring inside its polygon's toggles it off (even-odd).
  if (!rings.empty()) cv::fillPoly(out, rings, cv::Scalar(255), cv::LINE_8, kShift);
  return out;
}

Result<RectifyOptions> ArenaRasterOptions(const ArenaFloor& f, double mm_per_px) {
  RectifyOptions r;
  r.mm_per_px = mm_per_px;
  r.min_mm = f.arena.min_mm;
  r.max_mm = f.arena.max_mm;
  std::string why;
  if (!r.IsValid(&why)) return Error{why, "arena raster"};
  const double px = (f.arena.max_mm.x - f.arena.min_mm.x) / mm_per_px *
                    ((f.arena.max_mm.y - f.arena.min_mm.y) / mm_per_px);
  if (!(px >= 1 && px <= 40e6)) {
    return Error{fmt::format("the arena at {} mm per pixel would be {:.0f} pixels "
                             "(1 to 40 million)",
                             mm_per_px, px),
                 "arena raster"};
  }
  return r;
}

Result<ArenaRaster> DrawArena(const ArenaFloor& f, double mm_per_px) {
  Result<RectifyOptions> r = ArenaRasterOptions(f, mm_per_px);
  if (!r) return r.error();
  ArenaRaster a;
  a.raster = *r;
  a.free = RasteriseRegion(f.free, a.raster);
  a.coverable = RasteriseRegion(f.coverable, a.raster);
  return a;
}

RealRunMetrics ComputeRealRunMetricsFromImage(const ArenaFloor& f, const ArenaRaster& a,
                                              const cv::Mat& composite,
                                              double path_length_mm, double dx_mm) {
  RealRunMetrics m;
  cv::Mat covered = composite > 0;
  cv::bitwise_and(covered, a.coverable, covered);
  const double pixels = cv::countNonZero(a.coverable);
  m.coverable_mm2 = f.coverable.AreaMm2();
  m.covered_mm2 = pixels > 0 ? m.coverable_mm2 * cv::countNonZero(covered) / pixels : 0;
  m.metrics = ComputePathMetrics(m.covered_mm2, m.coverable_mm2, path_length_mm,
                                 StripMinimalPath(m.coverable_mm2, dx_mm));
  return m;
}

cv::Mat PathComposite(const std::vector<std::optional<Point2d>>& path, double diameter_mm,
                      const RectifyOptions& raster) {
  Footprint f;
  f.diameter_mm = diameter_mm;
  return PathComposite(path, f, raster);
}

cv::Mat PathComposite(const std::vector<std::optional<Point2d>>& path,
                      const Footprint& footprint, const RectifyOptions& raster) {
  const int w =
      static_cast<int>(std::ceil((raster.max_mm.x - raster.min_mm.x) / raster.mm_per_px));
  const int h =
      static_cast<int>(std::ceil((raster.max_mm.y - raster.min_mm.y) / raster.mm_per_px));
  cv::Mat counts = cv::Mat::zeros(h, w, CV_16U);
  const bool disc = footprint.shape == Footprint::Shape::kDisc;
  const double reach_mm = disc
                              ? 0.5 * footprint.diameter_mm
                              : 0.5 * std::hypot(footprint.width_mm, footprint.length_mm);
  const int r = static_cast<int>(std::ceil(reach_mm / raster.mm_per_px)) + 1;
  cv::Mat stamp;
  Point2d heading{1, 0};  // of a rectangle: the last direction of motion
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k]) continue;
    const cv::Point a = ToPx(raster, *path[k]);
    const bool has_next = k + 1 < path.size() && path[k + 1];
    const cv::Point b = has_next ? ToPx(raster, *path[k + 1]) : a;
    // The segment's footprint once into a patch, then added to the counts, so a
    // pixel under one segment counts one pass.
    cv::Rect box =
        cv::Rect(std::min(a.x, b.x) - r - 1, std::min(a.y, b.y) - r - 1,
                 std::abs(a.x - b.x) + 2 * r + 3, std::abs(a.y - b.y) + 2 * r + 3) &
        cv::Rect(0, 0, w, h);
    if (box.area() == 0) continue;
    stamp = cv::Mat::zeros(box.size(), CV_16U);
    if (disc) {
      // The capsule a-b of the disc's radius, its outline with sub-pixel vertices: a
      // pixel is in when its centre is.
      const Point2d pa = FloorToRectified(raster, *path[k]);
      const Point2d pb = has_next ? FloorToRectified(raster, *path[k + 1]) : pa;
      // Half a pixel in: the fill includes pixels its outline touches.
      const double rad_px = std::max(0.0, reach_mm / raster.mm_per_px - 0.5);
      const double along = std::atan2(pb.y - pa.y, pb.x - pa.x);
      constexpr int kHalf = 48;  // vertices per half circle
      constexpr double kScale = 1 << kShift;
      std::vector<cv::Point> capsule;
      capsule.reserve(2 * kHalf + 2);
      for (int end = 0; end < 2; ++end) {
        const Point2d& c = end == 0 ? pb : pa;
        for (int v = 0; v <= kHalf; ++v) {
          const double t = along - std::numbers::pi / 2 + end * std::numbers::pi +
                           std::numbers::pi * v / kHalf;
          capsule.emplace_back(cvRound((c.x + rad_px * std::cos(t) - box.x) * kScale),
                               cvRound((c.y + rad_px * std::sin(t) - box.y) * kScale));
        }
      }
      cv::fillConvexPoly(stamp, capsule, cv::Scalar(1), cv::LINE_8, kShift);
    } else {
      // A rectangle moving along its own heading sweeps a rectangle as wide as it
      // and as long as it plus the segment.
      if (has_next && Distance(*path[k], *path[k + 1]) > 1e-9) {
        const double len = Distance(*path[k], *path[k + 1]);
        heading = {(path[k + 1]->x - path[k]->x) / len,
                   (path[k + 1]->y - path[k]->y) / len};
      }
      const Point2d from = *path[k], to = has_next ? *path[k + 1] : *path[k];
      // Half a pixel in from each side: the polygon fill includes its boundary.
      const double half_px = 0.5 * raster.mm_per_px;
      const double hl = std::max(0.0, 0.5 * footprint.length_mm - half_px);
      const double hw = std::max(0.0, 0.5 * footprint.width_mm - half_px);
      const Point2d across{-heading.y, heading.x};
      const Point2d back{from.x - hl * heading.x, from.y - hl * heading.y};
      const Point2d front{to.x + hl * heading.x, to.y + hl * heading.y};
      const std::array<Point2d, 4> corners{
          Point2d{back.x + hw * across.x, back.y + hw * across.y},
          Point2d{front.x + hw * across.x, front.y + hw * across.y},
          Point2d{front.x - hw * across.x, front.y - hw * across.y},
          Point2d{back.x - hw * across.x, back.y - hw * across.y}};
      std::vector<cv::Point> poly;
      for (const Point2d& c : corners) poly.push_back(ToPx(raster, c) - box.tl());
      cv::fillConvexPoly(stamp, poly, cv::Scalar(1), cv::LINE_8);
    }
    // Only segments whose end moved add a pass; a robot standing still adds none
    // after its first frame.
    if (a == b && k > 0 && path[k - 1] && ToPx(raster, *path[k - 1]) == a) continue;
    counts(box) += stamp;
  }
  return counts;
}

cv::Mat ShadeComposite(const cv::Mat& composite, const ArenaRaster& a) {
  // Passes (or a mask's 1) through a table: darker green the more often covered.
  cv::Mat passes;
  if (composite.type() == CV_16U) {
    cv::Mat clamped;
    cv::min(composite, 255, clamped);
    clamped.convertTo(passes, CV_8U);
  } else {
    passes = (composite != 0) / 255;
  }
  cv::Mat table(1, 256, CV_8UC3);
  for (int n = 0; n < 256; ++n) {
    table.at<cv::Vec3b>(0, n) = cv::Vec3b(static_cast<uchar>(std::max(40, 230 - 40 * n)),
                                          static_cast<uchar>(std::max(60, 250 - 35 * n)),
                                          static_cast<uchar>(std::max(20, 190 - 40 * n)));
  }
  cv::Mat passes3, out;
  cv::merge(std::vector<cv::Mat>{passes, passes, passes}, passes3);
  cv::LUT(passes3, table, out);
  const cv::Mat none = passes == 0;
  out.setTo(cv::Scalar(255, 255, 255), none);
  out.setTo(cv::Scalar(215, 215, 215), none & (a.coverable == 0));
  out.setTo(cv::Scalar(0, 0, 0), a.free == 0);
  return out;
}

}  // namespace topocover
