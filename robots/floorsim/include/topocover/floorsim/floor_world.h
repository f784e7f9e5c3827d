// The continuous floor as range sensors and a disc robot meet it: obstacle surfaces
// as segments and solid discs, in floor millimetres, with the ray and contact queries
// every sensor model and the robot share.
#pragma once

#include "topocover/core/geometry.h"
#include "topocover/environment/arena.h"

#include <optional>
#include <vector>

namespace topocover::floorsim {

struct Segment {
  Point2d a, b;
};
struct Disc {
  Point2d centre;
  double radius = 0;
};
struct FloorWorld {
  std::vector<Segment> walls;
  std::vector<Disc> discs;
};

// Every obstacle surface of `arena` (Arena::SurfaceSegments: the outline, thin walls,
// the sides of thick ones) and its discs, in the arena's floor millimetres.
FloorWorld FloorWorldFromArena(const Arena& arena);

// Where a ray meets a surface: the distance along the ray, and the surface's unit
// normal there, on the side the ray came from.
struct RayHit {
  double distance = 0;
  Point2d normal;
};

// The first surface along the ray from `from` at `angle_rad` (floor frame) within
// `max_range`; nullopt when none.
std::optional<RayHit> CastRay(const FloorWorld& world, const Point2d& from,
                              double angle_rad, double max_range);

// The unit normal of surface `index` (a wall's index, or the walls' count plus a
// disc's: FanCaster's numbering) at `point`, on the side `direction` came from.
Point2d SurfaceNormal(const FloorWorld& world, int index, const Point2d& point,
                      const Point2d& direction);

// The angle between the ray's reverse and the surface's normal, radians in
// [0, pi/2]: 0 when the ray meets the surface square on.
double IncidenceAngle(const RayHit& hit, double ray_angle_rad);

double PointSegmentDistance(const Point2d& p, const Segment& s);

// Whether a disc of `radius` centred at `centre` overlaps any obstacle.
bool Collides(const FloorWorld& world, const Point2d& centre, double radius);

// The distance from `p` to the nearest obstacle surface (0 inside a disc).
double Clearance(const FloorWorld& world, const Point2d& p);

}  // namespace topocover::floorsim
