#include "topocover/evaluation/intervals.h"

#include "topocover/evaluation/image_path.h"
#include "topocover/evaluation/real_metrics.h"
#include "topocover/evaluation/swept_region.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <thread>
#include <tuple>

namespace topocover {
namespace {

// The median length of the steps between consecutive positions (0 without any).
double MedianStep(const std::vector<std::optional<Point2d>>& path) {
  std::vector<double> steps;
  for (std::size_t k = 1; k < path.size(); ++k)
    if (path[k] && path[k - 1]) steps.push_back(Distance(*path[k - 1], *path[k]));
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

// The farthest path between frames: a point between each two consecutive positions,
// as far from the chord's midpoint as the robot can have been going as far as on its
// neighbouring steps: a path that long bent at its middle (h = sqrt(l^2 - c^2) / 2
// for a step of l over a chord of c), to the side that the curve through the
// neighbours bends to. And each run's ends carried on by a step, the robot having
// moved on before the first frame that saw it and after the last.
std::vector<std::optional<Point2d>> FarthestBetweenFrames(
    const std::vector<std::optional<Point2d>>& p) {
  std::vector<std::optional<Point2d>> out;
  out.reserve(2 * p.size() + 8);
  auto present = [&](std::size_t k) { return k < p.size() && p[k].has_value(); };
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!p[k]) {
      out.push_back(std::nullopt);
      continue;
    }
    const bool starts = k == 0 || !p[k - 1], ends = !present(k + 1);
    if (starts && present(k + 1)) {
      const Point2d a = *p[k], b = *p[k + 1];
      out.push_back(Point2d{2 * a.x - b.x, 2 * a.y - b.y});
    }
    out.push_back(p[k]);
    if (ends) {
      if (k >= 1 && p[k - 1]) {
        const Point2d a = *p[k - 1], b = *p[k];
        out.push_back(Point2d{2 * b.x - a.x, 2 * b.y - a.y});
      }
      continue;
    }
    const Point2d a = *p[k], b = *p[k + 1];
    Point2d mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    if (k >= 1 && p[k - 1] && present(k + 2)) {
      const Point2d z = *p[k - 1], c = *p[k + 2];
      const Point2d curve{(-z.x + 9 * a.x + 9 * b.x - c.x) / 16,
                          (-z.y + 9 * a.y + 9 * b.y - c.y) / 16};
      const double bend = Distance(curve, mid);
      const double step = 0.5 * (Distance(z, a) + Distance(b, c)), chord = Distance(a, b);
      const double h = 0.5 * std::sqrt(std::max(0.0, step * step - chord * chord));
      if (bend > 1e-9) {
        mid = {mid.x + h * (curve.x - mid.x) / bend,
               mid.y + h * (curve.y - mid.y) / bend};
      }
    }
    out.push_back(mid);
  }
  return out;
}

// A bridged gap [begin, end) bent: the robot, going on at the track's median step
// `step`, went l = (end - begin + 1) step from the position a before the gap to the
// one b after, more than the chord c between them when it turned. Its path is taken
// as a run along its heading out of a, a straight run, and a run along its heading
// into b, the first longer than the last by the chord's reach along the first
// heading (a corner's first run ends at it, a U's arms end level), the whole l long.
// Where the headings are not both known, or cannot make a path that short, two
// straight runs through the farthest point a path of l bent at its middle gets from
// the chord. The gap's frames are spaced evenly along it.
void BendBridge(std::vector<std::optional<Point2d>>* path, std::size_t begin,
                std::size_t end, double step) {
  std::vector<std::optional<Point2d>>& p = *path;
  if (begin == 0 || end >= p.size() || !p[begin - 1] || !p[end]) return;
  const Point2d a = *p[begin - 1], b = *p[end];
  const double c = Distance(a, b), l = static_cast<double>(end - begin + 1) * step;
  if (!(l > c) || c < 1e-9) return;
  auto heading = [&](std::size_t from, std::size_t to) -> std::optional<Point2d> {
    if (from >= p.size() || to >= p.size() || !p[from] || !p[to]) return std::nullopt;
    const double dx = p[to]->x - p[from]->x, dy = p[to]->y - p[from]->y,
                 n = std::hypot(dx, dy);
    if (n < 1e-9) return std::nullopt;
    return Point2d{dx / n, dy / n};
  };
  // The headings over up to three steps either side (one step's is noisy).
  std::optional<Point2d> in, out;
  for (std::size_t k = 3; k >= 1 && !in; --k) {
    if (begin >= k + 1) in = heading(begin - 1 - k, begin - 1);
  }
  for (std::size_t k = 3; k >= 1 && !out; --k) out = heading(end, end + k);
  std::vector<Point2d> knots{a};
  // The run along the heading out of a is longer than the one into b by the chord's
  // reach along that heading (a U's arms end level; a corner's first run reaches it).
  const double ahead = in ? (b.x - a.x) * in->x + (b.y - a.y) * in->y : 0.0;
  auto arms = [&](double t_out) {
    const double t_in = t_out + ahead;
    const Point2d from{a.x + t_in * in->x, a.y + t_in * in->y},
        to{b.x - t_out * out->x, b.y - t_out * out->y};
    return std::tuple{from, to, t_in + t_out + Distance(from, to)};
  };
  const double least = std::max(0.0, -ahead);
  if (in && out && std::get<2>(arms(least)) <= l) {
    double lo = least, hi = least + l;  // as long as l somewhere between
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (std::get<2>(arms(mid)) < l ? lo : hi) = mid;
    }
    const auto [from, to, length] = arms(lo);
    knots.push_back(from);
    knots.push_back(to);
  } else {
    const Point2d mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    const double h = 0.5 * std::sqrt(l * l - c * c);
    // To the left of the chord, or the side the robot was turning to.
    Point2d normal{-(b.y - a.y) / c, (b.x - a.x) / c};
    if (in && in->x * (b.y - a.y) - in->y * (b.x - a.x) > 0)
      normal = {-normal.x, -normal.y};
    knots.push_back({mid.x + h * normal.x, mid.y + h * normal.y});
  }
  knots.push_back(b);
  std::vector<double> at{0.0};  // the arc length at each knot
  for (std::size_t k = 1; k < knots.size(); ++k)
    at.push_back(at.back() + Distance(knots[k - 1], knots[k]));
  const std::size_t n = end - begin + 1;
  std::size_t seg = 1;
  for (std::size_t j = 1; j < n; ++j) {
    const double s = at.back() * static_cast<double>(j) / static_cast<double>(n);
    while (seg + 1 < knots.size() && at[seg] < s) ++seg;
    const double len = at[seg] - at[seg - 1];
    const double f = len > 1e-12 ? (s - at[seg - 1]) / len : 0.0;
    p[begin + j - 1] = Point2d{knots[seg - 1].x + f * (knots[seg].x - knots[seg - 1].x),
                               knots[seg - 1].y + f * (knots[seg].y - knots[seg - 1].y)};
  }
}

// The central 95% of `v`, widened to hold `estimate`.
MetricInterval Central95(std::vector<double> v, double estimate) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
  };
  return {std::min(estimate, at(0.025)), std::max(estimate, at(0.975))};
}

}  // namespace

bool IntervalOptions::IsValid(std::string* error) const {
  if (resamples < 10 || resamples > 100000) {
    if (error) *error = "the resamples must be 10 to 100000";
    return false;
  }
  if (!(min_track_sigma_px >= 0 && min_track_sigma_px <= 100)) {
    if (error) *error = "the tracker's least per-frame error must be 0 to 100 px";
    return false;
  }
  if (!(height_sigma_mm >= 0 && height_sigma_mm <= 1000)) {
    if (error) *error = "the robot height's sigma must be 0 to 1000 mm";
    return false;
  }
  if (!(raster_mm_per_px >= 0 && raster_mm_per_px <= 100)) {
    if (error) *error = "the resamples' raster must be 0 to 100 mm per pixel";
    return false;
  }
  if (!(arc_tolerance_mm > 0) || threads < 0 || threads > 64) {
    if (error) *error = "the arc tolerance must be > 0 and the threads 0 to 64";
    return false;
  }
  return true;
}

MetricIntervals ResampleIntervals(const ArenaFloor& arena, const RunForIntervals& run,
                                  const IntervalOptions& o) {
  std::vector<bool> seen(run.path.size());
  for (std::size_t i = 0; i < run.path.size(); ++i) seen[i] = run.path[i].px.has_value();
  const std::vector<std::pair<std::size_t, std::size_t>> bridged =
      ShortGaps(seen, run.max_gap_frames);
  // The estimate's path on the floor, as its C was computed.
  const std::vector<std::optional<Point2d>> estimate_path =
      FloorPath(run.path, run.floor, run.height_mm, run.max_gap_frames);
  const double gap_step_mm = MedianStep(estimate_path);
  std::vector<double> c_of(o.resamples, 0.0);
  std::vector<std::optional<double>> l_of(o.resamples);
  // Each frame's derivatives of its floor position by the calibration's parameters,
  // for the linearised draws of the calibration.
  std::vector<std::vector<double>> jacobians(run.path.size());
  for (std::size_t i = 0; i < run.path.size(); ++i) {
    if (run.path[i].px)
      jacobians[i] = FloorJacobian(run.floor, *run.path[i].px, run.height_mm);
  }
  // C on the raster: the coverable floor drawn once, each path's sweep on it.
  struct CoverRaster {
    RectifyOptions raster;
    cv::Mat coverable;
    double pixels = 0;
    double c_estimate = 0;  // of the estimate's path
  };
  std::optional<CoverRaster> cover;
  const double coverable_mm2 = arena.coverable.AreaMm2();
  auto raster_c = [&](const std::vector<std::optional<Point2d>>& path) {
    cv::Mat swept = SweptMask(path, run.footprint, cover->raster);
    cv::bitwise_and(swept, cover->coverable, swept);
    return cv::countNonZero(swept) / cover->pixels;
  };
  if (o.raster_mm_per_px > 0) {
    // At most 16 million pixels: coarser for a large arena.
    const double area_mm2 = (arena.arena.max_mm.x - arena.arena.min_mm.x) *
                            (arena.arena.max_mm.y - arena.arena.min_mm.y);
    const double mm_per_px = std::max(o.raster_mm_per_px, std::sqrt(area_mm2 / 16e6));
    if (Result<RectifyOptions> r = ArenaRasterOptions(arena, mm_per_px); r) {
      CoverRaster c{*r, RasteriseRegion(arena.coverable, *r)};
      c.pixels = cv::countNonZero(c.coverable);
      if (c.pixels > 0) {
        cover = std::move(c);
        cover->c_estimate = raster_c(estimate_path);
      }
    }
  }
  auto resample = [&](int k, const ArenaFloor& mine) {
    std::mt19937_64 rng(o.seed * 1000003ULL + static_cast<std::uint64_t>(k));
    std::normal_distribution<double> unit(0.0, 1.0);
    const std::vector<double> dp = SampleParameterOffsets(
        run.floor, o.seed * 7919ULL + static_cast<std::uint64_t>(k));
    const double h = std::max(0.0, run.height_mm + o.height_sigma_mm * unit(rng));
    // Each frame on the floor: its pixel with and without its noise, at this height,
    // moved as this draw of the calibration moves it.
    std::vector<std::optional<Point2d>> moved(run.path.size()), still(run.path.size());
    for (std::size_t i = 0; i < run.path.size(); ++i) {
      const ImagePathPoint& p = run.path[i];
      if (!p.px) continue;
      const double s = std::max(p.sigma_px, o.min_track_sigma_px);
      const Point2d noisy{p.px->x + s * unit(rng), p.px->y + s * unit(rng)};
      std::optional<Point2d> a = ImageToFloor(run.floor, noisy, h),
                             b = ImageToFloor(run.floor, *p.px, h);
      if (!a || !b) continue;
      const std::vector<double>& j = jacobians[i];
      if (!dp.empty() && j.size() == 2 * dp.size()) {
        double dx = 0, dy = 0;
        for (std::size_t q = 0; q < dp.size(); ++q) {
          dx += j[q] * dp[q];
          dy += j[dp.size() + q] * dp[q];
        }
        a = Point2d{a->x + dx, a->y + dy};
        b = Point2d{b->x + dx, b->y + dy};
      }
      moved[i] = a;
      still[i] = b;
    }
    BridgeGaps(&moved, run.max_gap_frames);
    BridgeGaps(&still, run.max_gap_frames);
    // Where the robot went between frames and across gaps is bounded, not drawn:
    // every other resample takes the chords, straight bridges and runs ending at
    // their frames, the others the farthest paths, so that the interval spans both
    // (a robot turning on the spot follows the chords, one turning as it goes
    // bends away from them).
    if (k % 2 == 1) {
      if (o.gaps) {
        // The same bend for both: it is where the robot went, not noise.
        for (const auto& [begin, end] : bridged) {
          for (auto* path : {&moved, &still}) BendBridge(path, begin, end, gap_step_mm);
        }
      }
      if (o.between_frames) {
        moved = FarthestBetweenFrames(moved);
        still = FarthestBetweenFrames(still);
      }
    }
    // The length from the path without the per-frame noise: independent jitter
    // would only lengthen it.
    if (cover) {
      const double c = std::clamp(run.c + raster_c(moved) - cover->c_estimate, 0.0, 1.0);
      const PathMetrics m =
          ComputePathMetrics(c * coverable_mm2, coverable_mm2, PathLength(still),
                             StripMinimalPath(coverable_mm2, run.dx_mm));
      c_of[k] = m.coverage;
      l_of[k] = m.l;
      return;
    }
    const RealRunMetrics r =
        ComputeRealRunMetrics(mine, SweptRegion(moved, run.footprint, o.arc_tolerance_mm),
                              PathLength(still), run.dx_mm);
    c_of[k] = r.metrics.coverage;
    l_of[k] = r.metrics.l;
  };
  const int workers =
      o.threads > 0
          ? o.threads
          : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 4);
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      // Each worker with its own copy of the coverable floor (GEOS objects are not
      // shared across threads).
      ArenaFloor mine;
      if (!cover) {
        mine = arena;
        mine.coverable = arena.coverable.Clone();
      }
      for (int k = w; k < o.resamples; k += workers) resample(k, mine);
    });
  }
  for (std::thread& t : pool) t.join();
  MetricIntervals out;
  out.resamples = o.resamples;
  out.c = Central95(c_of, run.c);
  std::vector<double> ls;
  for (const std::optional<double>& l : l_of)
    if (l) ls.push_back(*l);
  if (run.l && !ls.empty()) out.l = Central95(ls, *run.l);
  return out;
}

}  // namespace topocover
