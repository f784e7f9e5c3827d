// Many rays from one point at once (a laser scan): instead of meeting every ray with
// every surface, each surface is met only by the rays within the angle it subtends,
// so a scan costs about one angle per segment end plus one intersection per ray and
// surface it crosses.
#pragma once

#include "topocover/floorsim/floor_world.h"

#include <vector>

namespace topocover::floorsim {

class FanCaster {
 public:
  // Rays at first + k * step_rad, k = 0 .. count - 1 (count * step_rad <= 2 pi).
  FanCaster(double step_rad, int count);

  int count() const { return count_; }
  double step_rad() const { return step_; }

  // The distance along each ray from `origin` to the first surface, the ray k at
  // `first_rad + k * step_rad` (floor frame); +infinity where none lies within
  // `max_range`. A wall through the origin is met by every ray at 0; a disc the origin
  // lies inside is not seen (CastRay's rules). `surfaces`, when
  // given, gets which surface each ray met: a wall's index, the walls' count plus a
  // disc's, or -1.
  void Cast(const FloorWorld& world, const Point2d& origin, double first_rad,
            double max_range, std::vector<double>* distances,
            std::vector<int>* surfaces = nullptr) const;

 private:
  // Calls `hit(k)` for every ray k whose direction lies in the arc of `length`
  // (<= pi) starting `start` (relative to the first ray, in [0, 2 pi)).
  template <typename Hit>
  void ForRaysInArc(double start, double length, Hit hit) const;

  double step_;
  int count_;
  std::vector<double> cos_, sin_;  // of k * step
};

}  // namespace topocover::floorsim
