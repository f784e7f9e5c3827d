#include "topocover/floorsim/floor_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace topocover::floorsim {

FloorWorld FloorWorldFromArena(const Arena& arena) {
  FloorWorld world;
  for (const ArenaWall& s : arena.SurfaceSegments())
    world.walls.push_back({s.a_mm, s.b_mm});
  for (const ArenaDisc& d : arena.discs)
    world.discs.push_back({d.centre_mm, d.radius_mm});
  return world;
}

std::optional<RayHit> CastRay(const FloorWorld& world, const Point2d& o, double angle,
                              double max_range) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = std::numeric_limits<double>::infinity();
  Point2d normal;
  for (const Segment& s : world.walls) {
    const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
    const double den = dx * ey - dy * ex;
    if (std::abs(den) < 1e-12) continue;
    const double t = ((s.a.x - o.x) * ey - (s.a.y - o.y) * ex) / den;
    const double u = ((s.a.x - o.x) * dy - (s.a.y - o.y) * dx) / den;
    if (t >= 0 && u >= 0 && u <= 1 && t < best) {
      best = t;
      const double len = std::hypot(ex, ey);
      // The normal facing the ray's origin.
      normal = {-ey / len, ex / len};
      if (normal.x * dx + normal.y * dy > 0) normal = {-normal.x, -normal.y};
    }
  }
  for (const Disc& d : world.discs) {
    const double fx = o.x - d.centre.x, fy = o.y - d.centre.y;
    const double b = fx * dx + fy * dy, c = fx * fx + fy * fy - d.radius * d.radius;
    const double disc = b * b - c;
    if (disc < 0) continue;
    const double t = -b - std::sqrt(disc);
    if (t >= 0 && t < best) {
      best = t;
      normal = {(o.x + t * dx - d.centre.x) / d.radius,
                (o.y + t * dy - d.centre.y) / d.radius};
    }
  }
  if (!(best <= max_range)) return std::nullopt;
  return RayHit{best, normal};
}

Point2d SurfaceNormal(const FloorWorld& world, int index, const Point2d& p,
                      const Point2d& dir) {
  const auto i = static_cast<std::size_t>(index);
  if (i < world.walls.size()) {
    const Segment& s = world.walls[i];
    const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y, len = std::hypot(ex, ey);
    Point2d n{-ey / len, ex / len};
    if (n.x * dir.x + n.y * dir.y > 0) n = {-n.x, -n.y};
    return n;
  }
  const Disc& d = world.discs[i - world.walls.size()];
  return {(p.x - d.centre.x) / d.radius, (p.y - d.centre.y) / d.radius};
}

double IncidenceAngle(const RayHit& hit, double ray_angle_rad) {
  const double c =
      -(hit.normal.x * std::cos(ray_angle_rad) + hit.normal.y * std::sin(ray_angle_rad));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

double PointSegmentDistance(const Point2d& p, const Segment& s) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (s.a.x + t * dx), p.y - (s.a.y + t * dy));
}

bool Collides(const FloorWorld& world, const Point2d& c, double r) {
  for (const Segment& s : world.walls) {
    if (PointSegmentDistance(c, s) < r) return true;
  }
  for (const Disc& d : world.discs) {
    if (Distance(c, d.centre) < r + d.radius) return true;
  }
  return false;
}

double Clearance(const FloorWorld& world, const Point2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : world.walls) best = std::min(best, PointSegmentDistance(p, s));
  for (const Disc& d : world.discs)
    best = std::min(best, std::max(0.0, Distance(p, d.centre) - d.radius));
  return best;
}

}  // namespace topocover::floorsim
