#include "topocover/environment/random_arena.h"

#include "split_mix.h"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace topocover {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BSegment = bg::model::segment<BPoint>;
using BPolygon = bg::model::polygon<BPoint, false, false>;  // counter-clockwise, open

constexpr double kTwoPi = 2 * std::numbers::pi;

double HalfMm(double v) { return std::round(v * 2.0) / 2.0; }

// What the generator has drawn: walls as segments, discs, the closed regions the
// start must not fall in (a box's inside), and the region it must (a polygon room).
struct Draft {
  double w = 0, h = 0;
  std::vector<BSegment> walls;
  std::vector<std::pair<BPoint, double>> discs;
  std::vector<BPolygon> solids;
  std::optional<BPolygon> room;
};

void AddPolygon(Draft* d, const std::vector<BPoint>& ring) {
  for (std::size_t k = 0; k < ring.size(); ++k)
    d->walls.push_back({ring[k], ring[(k + 1) % ring.size()]});
}

BPolygon PolygonOf(const std::vector<BPoint>& ring) {
  BPolygon p;
  for (const BPoint& q : ring) bg::append(p.outer(), q);
  bg::correct(p);
  return p;
}

// Vertices round the centre at `angles`, `radius(angle)` out, rounded to 0.5 mm.
std::vector<BPoint> Ring(double cx, double cy, const std::vector<double>& angles,
                         const std::vector<double>& radii) {
  std::vector<BPoint> ring;
  for (std::size_t k = 0; k < angles.size(); ++k)
    ring.emplace_back(HalfMm(cx + radii[k] * std::cos(angles[k])),
                      HalfMm(cy + radii[k] * std::sin(angles[k])));
  return ring;
}

// The ellipse inscribed in the rectangle, `margin` inside: its radius at `angle`.
double EllipseRadius(double a, double b, double angle) {
  return a * b / std::hypot(b * std::cos(angle), a * std::sin(angle));
}

void Polygon(SplitMix& rng, Draft* d, const std::string& kind) {
  const double cx = d->w / 2, cy = d->h / 2, a = d->w / 2 - 5, b = d->h / 2 - 5;
  std::vector<double> angles, radii;
  if (kind == "regular") {
    const int n = rng.Int(5, 8);
    const double turn = rng.Uniform(0, kTwoPi / n), r = std::min(a, b);
    for (int k = 0; k < n; ++k) {
      angles.push_back(turn + kTwoPi * k / n);
      radii.push_back(r);
    }
  } else {
    // Convex: on the ellipse; concave: pulled in towards the centre, star-shaped.
    const int n = kind == "convex" ? rng.Int(5, 9) : rng.Int(6, 10);
    const double turn = rng.Uniform(0, kTwoPi);
    for (int k = 0; k < n; ++k) {
      const double angle = turn + kTwoPi * (k + rng.Uniform(-0.3, 0.3)) / n;
      angles.push_back(angle);
      const double full = EllipseRadius(a, b, angle);
      radii.push_back(kind == "convex" ? full : full * rng.Uniform(0.55, 1.0));
    }
  }
  const std::vector<BPoint> ring = Ring(cx, cy, angles, radii);
  AddPolygon(d, ring);
  d->room = PolygonOf(ring);
}

// Up to three boxes at any rotation and two cylinders, each kept twice the body's
// width from the walls and from each other (their bounding circles).
void Boxes(SplitMix& rng, Draft* d, double gap) {
  std::vector<std::pair<BPoint, double>> taken;  // bounding circles
  auto place = [&](double bound) -> std::optional<BPoint> {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const BPoint c(rng.Uniform(bound + gap, d->w - bound - gap),
                     rng.Uniform(bound + gap, d->h - bound - gap));
      const bool clear = std::all_of(taken.begin(), taken.end(), [&](const auto& t) {
        return bg::distance(c, t.first) >= bound + t.second + gap;
      });
      if (clear) return c;
    }
    return std::nullopt;
  };
  const int boxes = rng.Int(1, 3), cylinders = rng.Int(0, 2);
  for (int k = 0; k < boxes; ++k) {
    const double sx = rng.Uniform(60, 160), sy = rng.Uniform(60, 160);
    const double turn = rng.Uniform(0, std::numbers::pi),
                 bound = 0.5 * std::hypot(sx, sy);
    const std::optional<BPoint> c = place(bound);
    if (!c) continue;
    taken.emplace_back(*c, bound);
    std::vector<BPoint> ring;
    for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const double x = 0.5 * u * sx, y = 0.5 * v * sy;
      ring.emplace_back(HalfMm(c->x() + x * std::cos(turn) - y * std::sin(turn)),
                        HalfMm(c->y() + x * std::sin(turn) + y * std::cos(turn)));
    }
    AddPolygon(d, ring);
    d->solids.push_back(PolygonOf(ring));
  }
  for (int k = 0; k < cylinders; ++k) {
    const double r = HalfMm(rng.Uniform(20, 50));
    const std::optional<BPoint> c = place(r);
    if (!c) continue;
    taken.emplace_back(*c, r);
    d->discs.emplace_back(BPoint(HalfMm(c->x()), HalfMm(c->y())), r);
  }
}

// A wall across the room, up to 30 degrees off square and ending at least a tenth of
// the width from the side walls, with a gap of two to three body widths somewhere
// along its middle.
void Passage(SplitMix& rng, Draft* d, double body) {
  // Both ends a tenth of the width inside the side walls.
  const double x_mid = rng.Uniform(0.35, 0.65) * d->w;
  const double limit = std::min(std::tan(std::numbers::pi / 6) * d->h / 2,
                                std::min(x_mid, d->w - x_mid) - 0.1 * d->w);
  const double dx = rng.Uniform(-limit, limit);
  const BPoint bottom(HalfMm(x_mid - dx), 0), top(HalfMm(x_mid + dx), d->h);
  const double length = bg::distance(bottom, top);
  const double gap = rng.Uniform(2 * body, 3 * body);
  const double at = rng.Uniform(0.25 * length, 0.75 * length - gap);
  auto along = [&](double s) {
    return BPoint(HalfMm(bottom.x() + (top.x() - bottom.x()) * s / length),
                  HalfMm(bottom.y() + (top.y() - bottom.y()) * s / length));
  };
  d->walls.push_back({bottom, along(at)});
  d->walls.push_back({along(at + gap), top});
}

// A start `body / 2 + 10` mm clear of every wall and disc, inside the room if there
// is one and outside every box; the first of up to 2,000 draws.
std::optional<StartSpec> Start(SplitMix& rng, const Draft& d, double body) {
  const double clearance = 0.5 * body + 10;
  const std::vector<BSegment> outline = {{BPoint(0, 0), BPoint(d.w, 0)},
                                         {BPoint(d.w, 0), BPoint(d.w, d.h)},
                                         {BPoint(d.w, d.h), BPoint(0, d.h)},
                                         {BPoint(0, d.h), BPoint(0, 0)}};
  for (int attempt = 0; attempt < 2000; ++attempt) {
    const BPoint p(HalfMm(rng.Uniform(clearance, d.w - clearance)),
                   HalfMm(rng.Uniform(clearance, d.h - clearance)));
    if (d.room && !bg::within(p, *d.room)) continue;
    if (std::any_of(d.solids.begin(), d.solids.end(),
                    [&](const BPolygon& s) { return bg::covered_by(p, s); }))
      continue;
    auto near = [&](const BSegment& s) { return bg::distance(p, s) < clearance; };
    if (std::any_of(d.walls.begin(), d.walls.end(), near) ||
        std::any_of(outline.begin(), outline.end(), near))
      continue;
    if (std::any_of(d.discs.begin(), d.discs.end(), [&](const auto& c) {
          return bg::distance(p, c.first) < c.second + clearance;
        }))
      continue;
    return StartSpec{p.x(), p.y(), static_cast<Heading>(rng.Int(0, 3))};
  }
  return std::nullopt;
}

}  // namespace

bool RandomArenaOptions::IsValid(std::string* error) const {
  if (!(min_side_mm >= 200 && min_side_mm <= max_side_mm && max_side_mm <= 10000) ||
      !(body_mm >= 10 && body_mm <= 0.25 * min_side_mm)) {
    if (error)
      *error =
          "random arena: sides must satisfy 200 <= min <= max <= 10000 mm and the body "
          "be 10 mm to a quarter of the smallest side";
    return false;
  }
  return true;
}

RandomArena MakeRandomArena(std::uint64_t seed, const RandomArenaOptions& o) {
  static const char* kKinds[] = {"convex", "concave", "regular", "boxes", "passage"};
  // Another draw of the same seed's stream until the start finds room (rare).
  for (std::uint64_t round = 0;; ++round) {
    SplitMix rng(seed * 0x100000001b3ull + round);
    RandomArena out;
    out.kind = kKinds[rng.Int(0, 4)];
    Draft d;
    d.w = std::round(rng.Uniform(o.min_side_mm, o.max_side_mm));
    d.h = std::round(rng.Uniform(o.min_side_mm, o.max_side_mm));
    if (out.kind == "boxes")
      Boxes(rng, &d, 2 * o.body_mm);
    else if (out.kind == "passage")
      Passage(rng, &d, o.body_mm);
    else
      Polygon(rng, &d, out.kind);
    const std::optional<StartSpec> start = Start(rng, d, o.body_mm);
    if (!start) continue;
    Environment& env = out.env;
    env.unit = LengthUnit::kMillimetres;
    env.width = d.w;
    env.height = d.h;
    env.source = "random-arena:" + std::to_string(seed);
    for (const BSegment& s : d.walls)
      env.shapes.push_back(
          LineShape{s.first.x(), s.first.y(), s.second.x(), s.second.y()});
    for (const auto& [c, r] : d.discs) env.shapes.push_back(CircleShape{c.x(), c.y(), r});
    env.start = start;
    return out;
  }
}

}  // namespace topocover
