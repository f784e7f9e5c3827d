#include "topocover/core/sensor_stencil.h"

#include "topocover/core/geometry.h"

#include <algorithm>
#include <cmath>

namespace topocover {

bool InSector(const SectorField& field, double forward, double left) {
  const double offset = WrapAngle(std::atan2(left, forward) - field.bearing_rad);
  // Half-open [-half_width, +half_width): closed at the clockwise edge. A small
  // tolerance makes the rule exact for centres on an edge up to rounding.
  constexpr double kEps = 1e-12;
  return offset >= -field.half_width_rad - kEps && offset < field.half_width_rad - kEps;
}

std::vector<StencilCell> SectorCells(const SectorField& field) {
  std::vector<StencilCell> cells;
  const int reach = static_cast<int>(std::floor(field.range_cells));
  for (int f = -reach; f <= reach; ++f) {
    for (int l = -reach; l <= reach; ++l) {
      if (f == 0 && l == 0) continue;
      const double d = std::sqrt(static_cast<double>(f * f + l * l));
      if (d > field.range_cells || !InSector(field, f, l)) continue;
      cells.push_back({f, l, d});
    }
  }
  std::stable_sort(
      cells.begin(), cells.end(),
      [](const StencilCell& a, const StencilCell& b) { return a.distance < b.distance; });
  return cells;
}

std::vector<StencilCell> FieldCells(const SectorField& field) {
  std::vector<StencilCell> cells = SectorCells(field);
  if (field.half_width_rad >= kNarrowFieldHalfWidthRad) return cells;
  // The centre line, sampled every 1/64 cell: the cell (f, l) spans f +/- 0.5,
  // l +/- 0.5 round the robot's centre.
  const double cf = std::cos(field.bearing_rad), cl = std::sin(field.bearing_rad);
  for (double t = 0; t <= field.range_cells; t += 1.0 / 64) {
    const int f = static_cast<int>(std::lround(t * cf)),
              l = static_cast<int>(std::lround(t * cl));
    if (f == 0 && l == 0) continue;
    const double d = std::sqrt(static_cast<double>(f * f + l * l));
    if (d > field.range_cells) continue;
    const bool known = std::any_of(cells.begin(), cells.end(), [&](const StencilCell& c) {
      return c.forward == f && c.left == l;
    });
    if (!known) cells.push_back({f, l, d});
  }
  std::stable_sort(
      cells.begin(), cells.end(),
      [](const StencilCell& a, const StencilCell& b) { return a.distance < b.distance; });
  return cells;
}

}  // namespace topocover
