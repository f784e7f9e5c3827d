// The known-map boustrophedon on a continuous floor (floor_oracle.h).
#include "topocover/evaluation/floor_oracle.h"

#include "topocover/evaluation/real_metrics.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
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
  if (!(speed_mm_s > 0.0) || !std::isfinite(speed_mm_s))
    return fail("the speed must be positive");
  return true;
}

namespace {

constexpr double kArcTolerance = 0.01;  // mm: the planning geometry's chords
constexpr double kOnRing = 0.5;         // mm: a point this near a ring lies on it

Point2d Add(const Point2d& a, const Point2d& b, double k) {
  return {a.x + k * b.x, a.y + k * b.y};
}
double Dot(const Point2d& a, const Point2d& b) { return a.x * b.x + a.y * b.y; }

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
  // The free pixel nearest `p`'s, within 8 pixels; {-1, -1} when none.
  cv::Point NearestFree(const Point2d& p) const {
    const cv::Point c = PixelOf(p);
    cv::Point best{-1, -1};
    double d = std::numeric_limits<double>::infinity();
    for (int dr = -8; dr <= 8; ++dr)
      for (int dc = -8; dc <= 8; ++dc)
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

// Dijkstra on the raster from `from` to the nearest pixel holding a target of an
// undriven chord: the target, the way there (floor points, from's pixel first) and
// its length, mm. No target reachable: chord -1.
struct Found {
  Target target;
  std::vector<Point2d> way;
  double length_mm = 0;
};

Found NearestTarget(const TravelRaster& t, const Point2d& from,
                    const std::vector<std::vector<Target>>& targets,
                    const std::vector<Chord>& chords, double mm_per_px) {
  Found found;
  const cv::Point s = t.NearestFree(from);
  if (s.x < 0) return found;
  const int w = t.Width(), h = t.Height();
  std::vector<float> dist(static_cast<std::size_t>(w) * h,
                          std::numeric_limits<float>::infinity());
  std::vector<int> parent(dist.size(), -1);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int start = s.y * w + s.x;
  dist[start] = 0;
  open.push({0.f, start});
  static constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    for (const Target& tg : targets[i]) {
      if (chords[tg.chord].driven) continue;
      found.target = tg;
      found.length_mm = d * mm_per_px;
      for (int k = i; k >= 0; k = parent[k]) found.way.push_back(t.FloorOf(k % w, k / w));
      std::reverse(found.way.begin(), found.way.end());
      return found;
    }
    const int c = i % w, r = i / w;
    for (int k = 0; k < 8; ++k) {
      const int nc = c + kDc[k], nr = r + kDr[k];
      if (!t.Free(nc, nr)) continue;
      const float nd = d + (k < 4 ? 1.f : static_cast<float>(std::numbers::sqrt2));
      const int j = nr * w + nc;
      if (nd < dist[j]) {
        dist[j] = nd;
        parent[j] = i;
        open.push({nd, j});
      }
    }
  }
  return found;
}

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

double PolylineLength(const std::vector<Point2d>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += Distance(p[i - 1], p[i]);
  return l;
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
    return Error{
        "the start is more than 8 raster pixels from where the body keeps its "
        "gap",
        "floor oracle"};
  std::vector<std::vector<Target>> targets(static_cast<std::size_t>(travel.Width()) *
                                           travel.Height());
  for (int k = 0; k < static_cast<int>(chords.size()); ++k)
    for (bool at_a : {true, false}) {
      const cv::Point px = travel.NearestFree(at_a ? chords[k].a : chords[k].b);
      if (px.x >= 0) targets[px.y * travel.Width() + px.x].push_back({k, at_a});
    }

  FloorOraclePlan plan;
  plan.path_mm.push_back(start_mm);
  auto append = [&](const std::vector<Point2d>& pts) {
    for (const Point2d& p : pts)
      if (Distance(p, plan.path_mm.back()) > 1e-6) plan.path_mm.push_back(p);
  };
  auto travel_to = [&](const Point2d& to) {
    const Point2d here = plan.path_mm.back();
    if (travel.StraightFree(here, to)) {
      append({to});
      return;
    }
    std::vector<std::vector<Target>> one(targets.size());
    const std::vector<Chord> goal{{to, to}};
    if (const cv::Point px = travel.NearestFree(to); px.x >= 0)
      one[px.y * travel.Width() + px.x].push_back({0, true});
    Found f = NearestTarget(travel, here, one, goal, o.travel_mm_per_px);
    f.way.insert(f.way.begin(), here);
    f.way.push_back(to);
    append(CutCorners(travel, f.way));
  };
  bool on_ring = false;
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
      const double before = PolylineLength(plan.path_mm);
      travel_to(rings[best].points[vertex]);
      const auto& pts = rings[best].points;
      for (std::size_t i = 1; i <= pts.size(); ++i)
        append({pts[(vertex + i) % pts.size()]});
      plan.perimeter_mm += PolylineLength(plan.path_mm) - before;
      on_ring = true;
    }
  }
  for (bool first = !on_ring;; first = false) {
    const Point2d here = plan.path_mm.back();
    Found f = NearestTarget(travel, here, targets, chords, o.travel_mm_per_px);
    if (f.target.chord < 0) break;  // every chord the raster reaches is driven
    Chord& chord = chords[f.target.chord];
    const Point2d to = f.target.at_a ? chord.a : chord.b;
    const Point2d end = f.target.at_a ? chord.b : chord.a;
    const double before = PolylineLength(plan.path_mm);
    const RingPosition p = Locate(rings, here), q = Locate(rings, to);
    double walk_mm = std::numeric_limits<double>::infinity();
    std::vector<Point2d> walk;
    if (!first && p.ring >= 0 && p.ring == q.ring)
      walk = RingWalk(rings[p.ring], p, q, here, to, &walk_mm);
    if (walk_mm <= o.contour_ratio * std::max(f.length_mm, Distance(here, to))) {
      append(walk);
      ++plan.contour_joins;
    } else if (travel.StraightFree(here, to)) {
      append({to});
      ++plan.straight_joins;
    } else {
      f.way.insert(f.way.begin(), here);
      f.way.push_back(to);
      append(CutCorners(travel, f.way));
      ++plan.planned_travels;
    }
    plan.join_mm += PolylineLength(plan.path_mm) - before;
    append({end});
    plan.strip_mm += Distance(to, end);
    chord.driven = true;
    ++plan.strips;
  }
  for (const Chord& c : chords) plan.unreached_strips += c.driven ? 0 : 1;
  double t = 0;
  plan.times_s.push_back(0);
  for (std::size_t i = 1; i < plan.path_mm.size(); ++i) {
    t += Distance(plan.path_mm[i - 1], plan.path_mm[i]) / o.speed_mm_s;
    plan.times_s.push_back(t);
  }
  return plan;
}

}  // namespace topocover
