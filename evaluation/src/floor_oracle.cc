// The known-map boustrophedon on a continuous floor (floor_oracle.h).
#include "topocover/evaluation/floor_oracle.h"

#include "topocover/evaluation/real_metrics.h"

#include <fmt/core.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

namespace topocover {

bool FloorOracleOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(strip_step_mm >= 0.0) || !std::isfinite(strip_step_mm))
    return fail("the strip step must be a non-negative length (0: the body's diameter)");
  if (!(gap_mm >= 0.0) || !std::isfinite(gap_mm))
    return fail("the gap must be a non-negative length");
  if (!std::isfinite(strip_angle_deg)) return fail("the strip angle must be finite");
  if (!(contour_ratio >= 1.0) || !std::isfinite(contour_ratio))
    return fail("the contour ratio must be at least 1");
  if (!(travel_mm_per_px > 0.0 && travel_mm_per_px <= 20.0))
    return fail("the travel raster must be in (0, 20] mm per pixel");
  return true;
}

namespace {

constexpr double kArcTolerance = 0.01;  // mm: the planning geometry's chords
constexpr double kOnRing = 0.5;         // mm: a point this near a ring lies on it

// A strip's chord of the space.
struct Chord {
  Point2d a, b;
  bool driven = false;
};

// The space's rings (outer and holes), each with the arc length at its vertices.
struct Ring {
  std::vector<Point2d> points;  // not closed
  std::vector<double> at;       // arc length at each point; at.back() + last edge = total
  double total = 0;
};

struct RingPosition {
  int ring = -1;
  int edge = 0;  // from points[edge] to points[edge + 1]
  double s = 0;  // arc length along the ring
};

std::vector<Ring> RingsOf(const FloorRegion& space) {
  std::vector<Ring> rings;
  auto add = [&](const std::vector<Point2d>& pts) {
    Ring r;
    r.points = pts;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      r.at.push_back(r.total);
      r.total += Distance(pts[i], pts[(i + 1) % pts.size()]);
    }
    rings.push_back(std::move(r));
  };
  for (const FloorPolygon& p : space.Polygons()) {
    add(p.outer);
    for (const auto& h : p.holes) add(h);
  }
  return rings;
}

// Where `p` lies on a ring, if within kOnRing of one.
RingPosition Locate(const std::vector<Ring>& rings, const Point2d& p) {
  RingPosition best;
  double nearest = kOnRing;
  for (int k = 0; k < static_cast<int>(rings.size()); ++k) {
    const Ring& r = rings[k];
    const int n = static_cast<int>(r.points.size());
    for (int i = 0; i < n; ++i) {
      const Point2d& a = r.points[i];
      const Point2d& b = r.points[(i + 1) % n];
      const Point2d ab{b.x - a.x, b.y - a.y};
      const double len2 = Dot(ab, ab);
      const double t =
          len2 > 0 ? std::clamp(Dot({p.x - a.x, p.y - a.y}, ab) / len2, 0.0, 1.0) : 0.0;
      const double d = Distance(p, Add(a, ab, t));
      if (d < nearest) {
        nearest = d;
        best = {k, i, r.at[i] + t * std::sqrt(len2)};
      }
    }
  }
  return best;
}

// The walk along one ring from `from` to `to` the shorter way round, both ends
// included.
std::vector<Point2d> RingWalk(const Ring& r, const RingPosition& from,
                              const RingPosition& to, const Point2d& p, const Point2d& q,
                              double* length) {
  const int n = static_cast<int>(r.points.size());
  double forward = to.s - from.s;
  if (forward < 0) forward += r.total;
  std::vector<Point2d> walk{p};
  const bool ahead = forward <= r.total - forward;
  *length = ahead ? forward : r.total - forward;
  // The ring's vertices strictly between the two positions, in walking order.
  for (int k = ahead ? 1 : 0; k <= n; ++k) {
    const int i = ahead ? (from.edge + k) % n : ((from.edge - k) % n + n) % n;
    double rel = ahead ? r.at[i] - from.s : from.s - r.at[i];
    if (rel < 0) rel += r.total;
    if (rel >= *length) break;
    walk.push_back(r.points[i]);
  }
  walk.push_back(q);
  return walk;
}

class TravelRaster {
 public:
  TravelRaster(const FloorRegion& space, const RectifyOptions& raster)
      : raster_(raster),
        // Pixels whose centre lies within 0.75 pixels of the space: a point on its
        // boundary falls in a free pixel.
        free_(RasteriseRegion(space.Buffer(0.75 * raster.mm_per_px, kArcTolerance),
                              raster)) {}

  int Width() const { return free_.cols; }
  int Height() const { return free_.rows; }
  bool Free(int c, int r) const {
    return c >= 0 && r >= 0 && c < free_.cols && r < free_.rows && free_.at<uchar>(r, c);
  }
  cv::Point PixelOf(const Point2d& p) const {
    const Point2d q = FloorToRectified(raster_, p);
    return {static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))};
  }
  Point2d FloorOf(int c, int r) const {
    return RectifiedToFloor(raster_, {double(c), double(r)});
  }
  // How far NearestFree looks, pixels.
  static constexpr int kSnapPx = 8;
  // The free pixel nearest `p`'s, within kSnapPx pixels; {-1, -1} when none.
  cv::Point NearestFree(const Point2d& p) const {
    const cv::Point c = PixelOf(p);
    cv::Point best{-1, -1};
    double d = std::numeric_limits<double>::infinity();
    for (int dr = -kSnapPx; dr <= kSnapPx; ++dr)
      for (int dc = -kSnapPx; dc <= kSnapPx; ++dc)
        if (Free(c.x + dc, c.y + dr) && std::hypot(dc, dr) < d) {
          d = std::hypot(dc, dr);
          best = {c.x + dc, c.y + dr};
        }
    return best;
  }
  // Whether the straight line a-b stays on free pixels (sampled every half pixel).
  bool StraightFree(const Point2d& a, const Point2d& b) const {
    const double len = Distance(a, b);
    const int n =
        std::max(1, static_cast<int>(std::ceil(len / (0.5 * raster_.mm_per_px))));
    for (int k = 0; k <= n; ++k) {
      const cv::Point px = PixelOf(Add(a, {b.x - a.x, b.y - a.y}, double(k) / n));
      if (!Free(px.x, px.y)) return false;
    }
    return true;
  }

 private:
  RectifyOptions raster_;
  cv::Mat free_;
};

// A target of the greedy search: a chord's end.
struct Target {
  int chord = -1;
  bool at_a = true;
};

// The result of a search: the target reached, the way there (floor points, the start's
// pixel first) and its length, mm. Nothing reachable: chord -1.
struct Found {
  Target target;
  std::vector<Point2d> way;
  double length_mm = 0;
};

// Dijkstra on the raster (8 neighbours), its buffers kept from one search to the next
// and only the pixels a search touched reset after it.
class RasterSearch {
 public:
  explicit RasterSearch(const TravelRaster& t)
      : t_(t),
        dist_(static_cast<std::size_t>(t.Width()) * t.Height(),
              std::numeric_limits<float>::infinity()),
        parent_(dist_.size(), -1) {}

  int PixelIndex(const cv::Point& px) const { return px.y * t_.Width() + px.x; }

  // From `from` to the nearest pixel i for which `pick(i)` names a target
  // (std::optional<Target>).
  template <class Pick>
  Found Nearest(const Point2d& from, Pick pick, double mm_per_px) {
    Found found;
    const cv::Point s = t_.NearestFree(from);
    if (s.x < 0) return found;
    const int w = t_.Width();
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    Relax(PixelIndex(s), 0.f, -1, open);
    static constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
      const auto [d, i] = open.top();
      open.pop();
      if (d > dist_[i]) continue;
      if (const std::optional<Target> tg = pick(i)) {
        found.target = *tg;
        found.length_mm = d * mm_per_px;
        for (int k = i; k >= 0; k = parent_[k])
          found.way.push_back(t_.FloorOf(k % w, k / w));
        std::reverse(found.way.begin(), found.way.end());
        break;
      }
      const int c = i % w, r = i / w;
      for (int k = 0; k < 8; ++k) {
        if (!t_.Free(c + kDc[k], r + kDr[k])) continue;
        Relax((r + kDr[k]) * w + c + kDc[k],
              d + (k < 4 ? 1.f : static_cast<float>(std::numbers::sqrt2)), i, open);
      }
    }
    for (int k : touched_) {
      dist_[k] = std::numeric_limits<float>::infinity();
      parent_[k] = -1;
    }
    touched_.clear();
    return found;
  }

 private:
  template <class Queue>
  void Relax(int j, float d, int from, Queue& open) {
    if (!(d < dist_[j])) return;
    if (std::isinf(dist_[j])) touched_.push_back(j);
    dist_[j] = d;
    parent_[j] = from;
    open.push({d, j});
  }

  const TravelRaster& t_;
  std::vector<float> dist_;
  std::vector<int> parent_;
  std::vector<int> touched_;
};

// The raster's way with its corners cut: from each kept point, on to the farthest
// point of the way that a straight line still reaches.
std::vector<Point2d> CutCorners(const TravelRaster& t, const std::vector<Point2d>& way) {
  std::vector<Point2d> out;
  std::size_t i = 0;
  out.push_back(way[0]);
  while (i + 1 < way.size()) {
    std::size_t j = i + 1;
    for (std::size_t k = way.size() - 1; k > i + 1; --k)
      if (t.StraightFree(way[i], way[k])) {
        j = k;
        break;
      }
    out.push_back(way[j]);
    i = j;
  }
  return out;
}

// The chords of `space` along lines in direction u, `step` apart across them.
std::vector<Chord> ChordsOf(const FloorRegion& space, const Point2d& u, double step) {
  const Point2d n{-u.y, u.x};
  double smin = std::numeric_limits<double>::infinity(), smax = -smin;
  double tmin = smin, tmax = -smin;
  for (const FloorPolygon& p : space.Polygons())
    for (const Point2d& v : p.outer) {
      smin = std::min(smin, Dot(v, n));
      smax = std::max(smax, Dot(v, n));
      tmin = std::min(tmin, Dot(v, u));
      tmax = std::max(tmax, Dot(v, u));
    }
  std::vector<Chord> chords;
  if (!(smax >= smin)) return chords;
  constexpr double kInset = 0.01, kHalf = 0.005;  // mm
  std::vector<double> lines;
  for (double s = smin + kInset; s <= smax - kInset; s += step) lines.push_back(s);
  if (lines.empty()) lines.push_back(0.5 * (smin + smax));
  if (lines.back() < smax - kInset - 1.0) lines.push_back(smax - kInset);
  for (double s : lines) {
    const Point2d o = Add({0, 0}, n, s);
    const FloorRegion line = FloorRegion::Polygon(
        {Add(Add(o, u, tmin - 1), n, -kHalf), Add(Add(o, u, tmax + 1), n, -kHalf),
         Add(Add(o, u, tmax + 1), n, kHalf), Add(Add(o, u, tmin - 1), n, kHalf)});
    std::vector<std::pair<double, double>> spans;
    for (const FloorPolygon& piece : space.Intersection(line).Polygons()) {
      double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
      for (const Point2d& v : piece.outer) {
        t0 = std::min(t0, Dot(v, u));
        t1 = std::max(t1, Dot(v, u));
      }
      spans.emplace_back(t0, t1);
    }
    std::sort(spans.begin(), spans.end());
    for (const auto& [t0, t1] : spans) chords.push_back({Add(o, u, t0), Add(o, u, t1)});
  }
  return chords;
}

}  // namespace

Result<FloorOraclePlan> PlanFloorOracle(const ArenaFloor& floor, const Point2d& start_mm,
                                        const FloorOracleOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) return Error{why, "floor oracle"};
  const double step = o.strip_step_mm > 0 ? o.strip_step_mm : floor.robot_diameter_mm;
  // The space: the part of the centres' region the start is in (or nearest), shrunk
  // by the gap, and of that again the part nearest the start.
  auto nearest_part = [&](const FloorRegion& region) {
    FloorRegion best;
    double d = std::numeric_limits<double>::infinity();
    for (const FloorRegion& part : region.Components())
      if (const double e = part.DistanceTo(start_mm); e < d) {
        d = e;
        best = part;
      }
    return std::pair{best, d};
  };
  const auto [centres, off] = nearest_part(floor.centres);
  if (centres.Empty() || off > 0.5 * floor.robot_diameter_mm)
    return Error{"the body does not fit at the start", "floor oracle"};
  const FloorRegion space =
      nearest_part(o.gap_mm > 0 ? centres.Buffer(-o.gap_mm, kArcTolerance) : centres)
          .first;
  if (space.Empty())
    return Error{"the body with its gap fits nowhere near the start", "floor oracle"};

  const double a = DegToRad(o.strip_angle_deg);
  std::vector<Chord> chords = ChordsOf(space, {std::cos(a), std::sin(a)}, step);
  const std::vector<Ring> rings = RingsOf(space);

  Result<RectifyOptions> raster = ArenaRasterOptions(floor, o.travel_mm_per_px);
  if (!raster) return raster.error();
  const TravelRaster travel(space, *raster);
  if (travel.NearestFree(start_mm).x < 0)
    return Error{fmt::format("the start is more than {:g} mm from where the body keeps "
                             "its gap",
                             TravelRaster::kSnapPx * o.travel_mm_per_px),
                 "floor oracle"};
  RasterSearch search(travel);
  // The chords' ends by the pixel they fall in.
  std::vector<std::vector<Target>> targets(static_cast<std::size_t>(travel.Width()) *
                                           travel.Height());
  for (int k = 0; k < static_cast<int>(chords.size()); ++k)
    for (bool at_a : {true, false}) {
      const cv::Point px = travel.NearestFree(at_a ? chords[k].a : chords[k].b);
      if (px.x >= 0) targets[search.PixelIndex(px)].push_back({k, at_a});
    }
  auto undriven_end = [&](int i) -> std::optional<Target> {
    for (const Target& tg : targets[i])
      if (!chords[tg.chord].driven) return tg;
    return std::nullopt;
  };

  FloorOraclePlan plan;
  plan.path_mm.push_back(start_mm);
  // Appends the points not already where the path ends; the length added.
  auto append = [&](const std::vector<Point2d>& pts) {
    double added = 0;
    for (const Point2d& p : pts)
      if (const double d = Distance(p, plan.path_mm.back()); d > 1e-6) {
        added += d;
        plan.path_mm.push_back(p);
      }
    return added;
  };
  // The raster's way from where the path ends to `to`, its corners cut.
  auto planned_way = [&](Found f, const Point2d& to) {
    f.way.insert(f.way.begin(), plan.path_mm.back());
    f.way.push_back(to);
    return CutCorners(travel, f.way);
  };
  // The way from where the path ends to `to`, straight or the raster's; its length,
  // or nullopt when the raster has no way there (nothing appended).
  auto travel_to = [&](const Point2d& to) -> std::optional<double> {
    if (travel.StraightFree(plan.path_mm.back(), to)) return append({to});
    const cv::Point px = travel.NearestFree(to);
    if (px.x < 0) return std::nullopt;
    const int goal = search.PixelIndex(px);
    const Found f = search.Nearest(
        plan.path_mm.back(),
        [goal](int i) {
          return i == goal ? std::optional<Target>(Target{}) : std::nullopt;
        },
        o.travel_mm_per_px);
    if (f.way.empty()) return std::nullopt;
    return append(planned_way(f, to));
  };
  if (o.perimeter_first) {
    // Each ring once round, nearest first: the outline's and every obstacle's.
    std::vector<bool> walked(rings.size(), false);
    for (std::size_t n = 0; n < rings.size(); ++n) {
      int best = -1, vertex = 0;
      double d = std::numeric_limits<double>::infinity();
      for (int k = 0; k < static_cast<int>(rings.size()); ++k) {
        if (walked[k]) continue;
        for (int i = 0; i < static_cast<int>(rings[k].points.size()); ++i)
          if (const double e = Distance(plan.path_mm.back(), rings[k].points[i]); e < d) {
            d = e;
            best = k;
            vertex = i;
          }
      }
      if (best < 0) break;
      walked[best] = true;
      const std::optional<double> there = travel_to(rings[best].points[vertex]);
      if (!there) {
        ++plan.unreached_rings;
        continue;
      }
      plan.perimeter_mm += *there;
      const auto& pts = rings[best].points;
      for (std::size_t i = 1; i <= pts.size(); ++i)
        plan.perimeter_mm += append({pts[(vertex + i) % pts.size()]});
    }
  }
  for (;;) {
    const Point2d here = plan.path_mm.back();
    const Found f = search.Nearest(here, undriven_end, o.travel_mm_per_px);
    if (f.target.chord < 0) break;  // every chord the raster reaches is driven
    Chord& chord = chords[f.target.chord];
    const Point2d to = f.target.at_a ? chord.a : chord.b;
    const Point2d end = f.target.at_a ? chord.b : chord.a;
    const RingPosition p = Locate(rings, here), q = Locate(rings, to);
    double walk_mm = std::numeric_limits<double>::infinity();
    std::vector<Point2d> walk;
    // Between strips (or from the rings walked first), not from the start.
    if ((plan.strips > 0 || o.perimeter_first) && p.ring >= 0 && p.ring == q.ring)
      walk = RingWalk(rings[p.ring], p, q, here, to, &walk_mm);
    if (walk_mm <= o.contour_ratio * std::max(f.length_mm, Distance(here, to))) {
      plan.join_mm += append(walk);
      ++plan.contour_joins;
    } else if (travel.StraightFree(here, to)) {
      plan.join_mm += append({to});
      ++plan.straight_joins;
    } else {
      plan.join_mm += append(planned_way(f, to));
      ++plan.planned_travels;
    }
    plan.strip_mm += append({end});
    chord.driven = true;
    ++plan.strips;
  }
  for (const Chord& c : chords) plan.unreached_strips += c.driven ? 0 : 1;
  return plan;
}

}  // namespace topocover
