#include "topocover/evaluation/arena_floor.h"

#include <cmath>
#include <limits>

namespace topocover {

bool FloorGeometryOptions::IsValid(std::string* error) const {
  if (!(arc_tolerance_mm > 0 && arc_tolerance_mm <= 1)) {
    if (error) *error = "the arc tolerance must be in (0, 1] mm";
    return false;
  }
  return true;
}

Result<ArenaFloor> BuildArenaFloor(const Arena& arena, double diameter_mm,
                                   const FloorGeometryOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) return Error{why, "floor geometry"};
  if (!(diameter_mm > 0) || !std::isfinite(diameter_mm))
    return Error{"the robot's diameter must be a positive number of mm", "arena"};
  const double r = 0.5 * diameter_mm, tol = o.arc_tolerance_mm;
  ArenaFloor f;
  f.arena = arena;
  f.robot_diameter_mm = diameter_mm;
  f.options = o;
  // Obstacles as areas (thick walls, discs) and as what keeps the centre off them:
  // each grown by the radius (a zero-thickness wall grows into a capsule).
  std::vector<FloorRegion> bodies, kept_off;
  for (const ArenaWall& w : arena.walls) {
    if (w.thickness_mm > 0) {
      const FloorRegion body =
          FloorRegion::SegmentBody(w.a_mm, w.b_mm, 0.5 * w.thickness_mm);
      bodies.push_back(body);
      kept_off.push_back(body.Buffer(r, tol));
    } else {
      kept_off.push_back(FloorRegion::PolylineSweep({w.a_mm, w.b_mm}, r, tol));
    }
  }
  for (const ArenaDisc& d : arena.discs) {
    if (d.radius_mm > 0)
      bodies.push_back(FloorRegion::Disc(d.centre_mm, d.radius_mm, tol));
    kept_off.push_back(FloorRegion::Disc(d.centre_mm, d.radius_mm + r, tol));
  }
  const FloorRegion inside = FloorRegion::Rectangle(arena.min_mm, arena.max_mm);
  f.free = inside.Difference(FloorRegion::UnionOf(bodies));
  const FloorRegion inner = FloorRegion::Rectangle(
      {arena.min_mm.x + r, arena.min_mm.y + r}, {arena.max_mm.x - r, arena.max_mm.y - r});
  f.centres = inner.Difference(FloorRegion::UnionOf(kept_off));
  f.coverable = f.centres.Buffer(r, tol).Intersection(f.free);
  return f;
}

bool RestrictToReachable(ArenaFloor* f, const Point2d& start) {
  const double r = 0.5 * f->robot_diameter_mm;
  const FloorRegion* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  const std::vector<FloorRegion> parts = f->centres.Components();
  for (const FloorRegion& part : parts) {
    const double d = part.DistanceTo(start);
    if (d <= r && d < best_d) {
      best_d = d;
      best = &part;
    }
  }
  if (!best) return false;
  f->centres = *best;
  f->coverable = best->Buffer(r, f->options.arc_tolerance_mm).Intersection(f->free);
  return true;
}

}  // namespace topocover
