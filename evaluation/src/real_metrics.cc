#include "topocover/evaluation/real_metrics.h"

#include <fmt/core.h>
#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <limits>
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

Result<std::vector<UncoveredBand>> UncoveredByEdgeDistance(
    const ArenaFloor& f, const FloorRegion& covered, const std::vector<double>& bounds) {
  for (std::size_t k = 0; k < bounds.size(); ++k)
    if (!(std::isfinite(bounds[k]) && bounds[k] > (k == 0 ? 0.0 : bounds[k - 1])))
      return Error{fmt::format("band bound {} ({:g} mm) must be finite, positive and "
                               "more than the one before",
                               k + 1, bounds[k]),
                   "uncovered floor bands"};
  const FloorRegion uncovered = f.coverable.Difference(covered);
  std::vector<UncoveredBand> bands;
  double from = 0, inside = uncovered.AreaMm2();  // the area at least `from` in
  for (double to : bounds) {
    const double deeper =
        uncovered.Intersection(f.coverable.Buffer(-to, f.options.arc_tolerance_mm))
            .AreaMm2();
    bands.push_back({from, to, inside - deeper});
    from = to;
    inside = deeper;
  }
  bands.push_back({from, std::numeric_limits<double>::infinity(), inside});
  return bands;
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

namespace {

// The raster's size in pixels.
cv::Size RasterSize(const RectifyOptions& raster) {
  return {
      static_cast<int>(std::ceil((raster.max_mm.x - raster.min_mm.x) / raster.mm_per_px)),
      static_cast<int>(
          std::ceil((raster.max_mm.y - raster.min_mm.y) / raster.mm_per_px))};
}

// How far the footprint reaches from its centre, mm.
double FootprintReach(const Footprint& footprint) {
  return footprint.shape == Footprint::Shape::kDisc
             ? 0.5 * footprint.diameter_mm
             : 0.5 * std::hypot(footprint.width_mm, footprint.length_mm);
}

// The outline of what the footprint sweeps from `from` to `to` (floor mm), as pixel
// vertices relative to `origin` with `*shift` fractional bits, for cv::fillConvexPoly:
// a pixel is in when its centre is. A disc sweeps a capsule; a rectangle moving along
// `heading` (its last direction of motion) a rectangle as wide as it and as long as it
// plus the segment.
std::vector<cv::Point> SweepOutline(const RectifyOptions& raster, const Point2d& from,
                                    const Point2d& to, const Footprint& footprint,
                                    const Point2d& heading, cv::Point origin,
                                    int* shift) {
  std::vector<cv::Point> poly;
  if (footprint.shape == Footprint::Shape::kDisc) {
    const Point2d pa = FloorToRectified(raster, from);
    const Point2d pb = FloorToRectified(raster, to);
    // Half a pixel in: the fill includes pixels its outline touches.
    const double rad_px =
        std::max(0.0, FootprintReach(footprint) / raster.mm_per_px - 0.5);
    // Each end's half circle: the unit half circle's vertices, computed once, turned to
    // face away from the other end (one cosine and sine a segment, not one a vertex).
    constexpr int kHalf = 48;  // vertices per half circle
    constexpr double kScale = 1 << kShift;
    static const std::array<Point2d, kHalf + 1> kUnitHalf = [] {
      std::array<Point2d, kHalf + 1> u;
      for (int v = 0; v <= kHalf; ++v)
        u[v] = {std::cos(std::numbers::pi * v / kHalf),
                std::sin(std::numbers::pi * v / kHalf)};
      return u;
    }();
    const double along = std::atan2(pb.y - pa.y, pb.x - pa.x);
    // The first end's half circle starts a quarter turn clockwise of `along`.
    const Point2d start{std::sin(along), -std::cos(along)};
    poly.reserve(2 * kHalf + 2);
    for (int end = 0; end < 2; ++end) {
      const Point2d& c = end == 0 ? pb : pa;
      const double sign = end == 0 ? 1.0 : -1.0;  // the second end half a turn on
      const double ux = sign * start.x, uy = sign * start.y;
      for (const Point2d& u : kUnitHalf) {
        const double dx = ux * u.x - uy * u.y, dy = uy * u.x + ux * u.y;
        poly.emplace_back(cvRound((c.x + rad_px * dx - origin.x) * kScale),
                          cvRound((c.y + rad_px * dy - origin.y) * kScale));
      }
    }
    *shift = kShift;
    return poly;
  }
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
  for (const Point2d& c : corners) poly.push_back(ToPx(raster, c) - origin);
  *shift = 0;
  return poly;
}

// Calls `segment(k, a, b, outline origin..)` for each segment of the path: its
// positions' pixels and its sweep's outline relative to `box`'s corner, `box` the
// segment's bounding box cut to the raster (skipped when empty).
template <typename Segment>
void ForEachSweptSegment(const std::vector<std::optional<Point2d>>& path,
                         const Footprint& footprint, const RectifyOptions& raster,
                         bool relative_to_box, Segment&& segment) {
  const cv::Size size = RasterSize(raster);
  const int r =
      static_cast<int>(std::ceil(FootprintReach(footprint) / raster.mm_per_px)) + 1;
  Point2d heading{1, 0};  // of a rectangle: the last direction of motion
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k]) continue;
    const cv::Point a = ToPx(raster, *path[k]);
    const bool has_next = k + 1 < path.size() && path[k + 1];
    const cv::Point b = has_next ? ToPx(raster, *path[k + 1]) : a;
    const cv::Rect box =
        cv::Rect(std::min(a.x, b.x) - r - 1, std::min(a.y, b.y) - r - 1,
                 std::abs(a.x - b.x) + 2 * r + 3, std::abs(a.y - b.y) + 2 * r + 3) &
        cv::Rect(0, 0, size.width, size.height);
    if (box.area() == 0) continue;
    if (has_next && Distance(*path[k], *path[k + 1]) > 1e-9) {
      const double len = Distance(*path[k], *path[k + 1]);
      heading = {(path[k + 1]->x - path[k]->x) / len,
                 (path[k + 1]->y - path[k]->y) / len};
    }
    int shift = 0;
    const std::vector<cv::Point> outline =
        SweepOutline(raster, *path[k], has_next ? *path[k + 1] : *path[k], footprint,
                     heading, relative_to_box ? box.tl() : cv::Point(0, 0), &shift);
    segment(k, a, b, box, outline, shift);
  }
}

}  // namespace

cv::Mat PathComposite(const std::vector<std::optional<Point2d>>& path,
                      const Footprint& footprint, const RectifyOptions& raster) {
  cv::Mat counts = cv::Mat::zeros(RasterSize(raster), CV_16U);
  cv::Mat stamp;
  ForEachSweptSegment(
      path, footprint, raster, true,
      [&](std::size_t k, cv::Point a, cv::Point b, const cv::Rect& box,
          const std::vector<cv::Point>& outline, int shift) {
        // The segment's footprint once into a patch, then added to the counts, so a
        // pixel under one segment counts one pass.
        stamp = cv::Mat::zeros(box.size(), CV_16U);
        cv::fillConvexPoly(stamp, outline, cv::Scalar(1), cv::LINE_8, shift);
        // Only segments whose end moved add a pass; a robot standing still adds none
        // after its first frame.
        if (a == b && k > 0 && path[k - 1] && ToPx(raster, *path[k - 1]) == a) return;
        counts(box) += stamp;
      });
  return counts;
}

cv::Mat SweptMask(const std::vector<std::optional<Point2d>>& path,
                  const Footprint& footprint, const RectifyOptions& raster) {
  cv::Mat mask = cv::Mat::zeros(RasterSize(raster), CV_8U);
  ForEachSweptSegment(path, footprint, raster, false,
                      [&](std::size_t, cv::Point, cv::Point, const cv::Rect&,
                          const std::vector<cv::Point>& outline, int shift) {
                        cv::fillConvexPoly(mask, outline, cv::Scalar(255), cv::LINE_8,
                                           shift);
                      });
  return mask;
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
