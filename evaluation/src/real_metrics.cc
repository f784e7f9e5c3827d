#include "topocover/evaluation/real_metrics.h"

#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>

namespace topocover {
namespace {

cv::Point ToPx(const RectifyOptions& r, const Point2d& p) {
  const Point2d q = FloorToRectified(r, p);
  return {cvRound(q.x), cvRound(q.y)};
}

}  // namespace

Result<ArenaRaster> RasteriseArena(const Environment& arena, double mm_per_px,
                                   double diameter_mm, double wall_mm) {
  if (arena.unit != LengthUnit::kMillimetres) {
    return Error{"an arena needs 'units mm'", arena.source, 1};
  }
  if (!(mm_per_px > 0 && mm_per_px <= 20))
    return Error{"mm per pixel must be in (0, 20]", "--mm-per-px"};
  const Point2d o = arena.origin.value_or(Point2d{0, 0});
  ArenaRaster a;
  a.raster.mm_per_px = mm_per_px;
  a.raster.min_mm = o;
  a.raster.max_mm = {o.x + arena.width, o.y + arena.height};
  std::string why;
  if (!a.raster.IsValid(&why)) return Error{why, arena.source};
  const int w = static_cast<int>(std::ceil(arena.width / mm_per_px));
  const int h = static_cast<int>(std::ceil(arena.height / mm_per_px));
  a.free = cv::Mat(h, w, CV_8U, cv::Scalar(255));
  const int wall_px = std::max(1, static_cast<int>(std::lround(wall_mm / mm_per_px)));
  cv::rectangle(a.free, cv::Rect(0, 0, w, h), cv::Scalar(0), wall_px);  // the outline
  for (const Shape& s : arena.shapes) {
    if (const auto* l = std::get_if<LineShape>(&s)) {
      cv::line(a.free, ToPx(a.raster, {o.x + l->x0, o.y + l->y0}),
               ToPx(a.raster, {o.x + l->x1, o.y + l->y1}), cv::Scalar(0), wall_px);
    } else {
      const auto& c = std::get<CircleShape>(s);
      cv::circle(a.free, ToPx(a.raster, {o.x + c.cx, o.y + c.cy}),
                 static_cast<int>(std::lround(c.r / mm_per_px)), cv::Scalar(0),
                 cv::FILLED);
    }
  }
  const int r = static_cast<int>(std::lround(0.5 * diameter_mm / mm_per_px));
  const cv::Mat disc =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  cv::Mat centres;
  cv::erode(a.free, centres, disc);
  cv::dilate(centres, a.coverable, disc);
  cv::bitwise_and(a.coverable, a.free, a.coverable);
  return a;
}

bool RestrictToReachable(ArenaRaster* a, const Point2d& start_mm, double diameter_mm) {
  const int r = static_cast<int>(std::lround(0.5 * diameter_mm / a->raster.mm_per_px));
  const cv::Mat disc =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  cv::Mat centres;
  cv::erode(a->free, centres, disc);
  // The centre pixel nearest the start, within a radius (the start may sit a little
  // off where the raster's walls let a centre be).
  const cv::Point s = ToPx(a->raster, start_mm);
  cv::Point seed(-1, -1);
  double best = 1e18;
  for (int y = std::max(0, s.y - r); y <= std::min(centres.rows - 1, s.y + r); ++y) {
    for (int x = std::max(0, s.x - r); x <= std::min(centres.cols - 1, s.x + r); ++x) {
      const double d = std::hypot(x - s.x, y - s.y);
      if (centres.at<uchar>(y, x) && d <= r && d < best) {
        best = d;
        seed = {x, y};
      }
    }
  }
  if (seed.x < 0) return false;
  cv::Mat mask = cv::Mat::zeros(centres.rows + 2, centres.cols + 2, CV_8U);
  cv::floodFill(centres, mask, seed, cv::Scalar(255), nullptr, cv::Scalar(0),
                cv::Scalar(0), 4 | cv::FLOODFILL_MASK_ONLY | (255 << 8));
  // Only the filled pixels (255): OpenCV marks others in the mask as it works.
  const cv::Mat reached = mask(cv::Rect(1, 1, centres.cols, centres.rows)) == 255;
  // New buffers: copies of the raster share the old one.
  cv::Mat grown, coverable;
  cv::dilate(reached, grown, disc);
  cv::bitwise_and(grown, a->free, coverable);
  a->coverable = coverable;
  return true;
}

bool Footprint::IsValid(std::string* error) const {
  const bool ok = shape == Shape::kDisc
                      ? diameter_mm > 0 && std::isfinite(diameter_mm)
                      : width_mm > 0 && length_mm > 0 && std::isfinite(width_mm) &&
                            std::isfinite(length_mm);
  if (!ok && error) *error = "the footprint's sizes must be positive millimetres";
  return ok;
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
  const int thick = std::max(
      1, static_cast<int>(std::lround(footprint.diameter_mm / raster.mm_per_px)));
  const int r =
      disc ? thick / 2 : static_cast<int>(std::ceil(reach_mm / raster.mm_per_px)) + 1;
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
      cv::line(stamp, a - box.tl(), b - box.tl(), cv::Scalar(1), thick, cv::LINE_8);
      cv::circle(stamp, a - box.tl(), r, cv::Scalar(1), cv::FILLED);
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

double StripMinimalPath(const ArenaRaster& a, double dx_mm) {
  if (!(dx_mm > 0)) return 0;
  const double mm = a.raster.mm_per_px;
  double total = 0;
  const int strip_px = std::max(1, static_cast<int>(std::lround(dx_mm / mm)));
  for (int x0 = 0; x0 < a.coverable.cols; x0 += strip_px) {
    const cv::Mat strip = a.coverable(
        cv::Rect(x0, 0, std::min(strip_px, a.coverable.cols - x0), a.coverable.rows));
    cv::Mat rows;
    cv::reduce(strip, rows, 1, cv::REDUCE_MAX);
    total += cv::countNonZero(rows) * mm;
  }
  return total;
}

cv::Mat ShadeComposite(const cv::Mat& composite, const ArenaRaster& a) {
  cv::Mat out(composite.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      const int n = composite.type() == CV_16U ? composite.at<std::uint16_t>(y, x)
                                               : (composite.at<uchar>(y, x) ? 1 : 0);
      if (!a.free.at<uchar>(y, x)) {
        out.at<cv::Vec3b>(y, x) = {0, 0, 0};
      } else if (n > 0) {
        out.at<cv::Vec3b>(y, x) =
            cv::Vec3b(static_cast<uchar>(std::max(40, 230 - 40 * n)),
                      static_cast<uchar>(std::max(60, 250 - 35 * n)),
                      static_cast<uchar>(std::max(20, 190 - 40 * n)));
      } else if (!a.coverable.at<uchar>(y, x)) {
        out.at<cv::Vec3b>(y, x) = {215, 215, 215};
      }
    }
  }
  return out;
}

RealRunMetrics ComputeRealRunMetrics(const ArenaRaster& a, const cv::Mat& composite,
                                     double path_length_mm, double dx_mm) {
  RealRunMetrics m;
  const double px_area = a.raster.mm_per_px * a.raster.mm_per_px;
  cv::Mat covered = composite > 0;
  cv::bitwise_and(covered, a.coverable, covered);
  m.covered_mm2 = cv::countNonZero(covered) * px_area;
  m.coverable_mm2 = cv::countNonZero(a.coverable) * px_area;
  m.metrics = ComputePathMetrics(m.covered_mm2, m.coverable_mm2, path_length_mm,
                                 StripMinimalPath(a, dx_mm));
  return m;
}

}  // namespace topocover
