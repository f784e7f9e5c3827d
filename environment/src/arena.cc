#include "topocover/environment/arena.h"

#include <cmath>

namespace topocover {

std::array<ArenaWall, 4> Arena::Outline() const {
  const Point2d a = min_mm, b{max_mm.x, min_mm.y}, c = max_mm, d{min_mm.x, max_mm.y};
  return {ArenaWall{a, b, 0}, ArenaWall{b, c, 0}, ArenaWall{c, d, 0}, ArenaWall{d, a, 0}};
}

std::vector<ArenaWall> Arena::SurfaceSegments() const {
  std::vector<ArenaWall> out;
  for (const ArenaWall& w : Outline()) out.push_back(w);
  for (const ArenaWall& w : walls) {
    const double len = Distance(w.a_mm, w.b_mm);
    if (w.thickness_mm <= 0 || len <= 0) {
      out.push_back({w.a_mm, w.b_mm, 0});
      continue;
    }
    const double h = 0.5 * w.thickness_mm;
    const double ux = (w.b_mm.x - w.a_mm.x) / len, uy = (w.b_mm.y - w.a_mm.y) / len;
    const Point2d a{w.a_mm.x - h * ux, w.a_mm.y - h * uy};
    const Point2d b{w.b_mm.x + h * ux, w.b_mm.y + h * uy};
    const Point2d n{-uy * h, ux * h};
    const Point2d p0{a.x + n.x, a.y + n.y}, p1{b.x + n.x, b.y + n.y},
        p2{b.x - n.x, b.y - n.y}, p3{a.x - n.x, a.y - n.y};
    out.push_back({p0, p1, 0});
    out.push_back({p1, p2, 0});
    out.push_back({p2, p3, 0});
    out.push_back({p3, p0, 0});
  }
  return out;
}

Result<Arena> ArenaFromEnvironment(const Environment& env,
                                   std::optional<double> wall_mm_override) {
  if (env.unit != LengthUnit::kMillimetres) {
    return Error{"an arena needs 'units mm'", env.source, 1};
  }
  const double wall = wall_mm_override.value_or(env.wall.value_or(0.0));
  if (!(wall >= 0) || !std::isfinite(wall)) {
    return Error{"the wall thickness must be a non-negative number of mm", env.source};
  }
  const Point2d o = env.origin.value_or(Point2d{0, 0});
  Arena a;
  a.min_mm = o;
  a.max_mm = {o.x + env.width, o.y + env.height};
  for (const Shape& s : env.shapes) {
    if (const auto* l = std::get_if<LineShape>(&s)) {
      a.walls.push_back({{o.x + l->x0, o.y + l->y0}, {o.x + l->x1, o.y + l->y1}, wall});
    } else {
      const auto& c = std::get<CircleShape>(s);
      a.discs.push_back({{o.x + c.cx, o.y + c.cy}, c.r});
    }
  }
  if (env.start) {
    a.start =
        Pose2d{o.x + env.start->x, o.y + env.start->y, HeadingAngle(env.start->heading)};
  }
  return a;
}

}  // namespace topocover
