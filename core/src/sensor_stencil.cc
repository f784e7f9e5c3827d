#include "topocover/core/sensor_stencil.h"

#include "topocover/core/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace topocover {

bool InSector(const SectorField& field, double forward, double left) {
  const double offset = WrapAngle(std::atan2(left, forward) - field.bearing_rad);
  // Half-open [-half_width, +half_width): closed at the clockwise edge. A small
  // tolerance makes the rule exact for centres on an edge up to rounding.
  constexpr double kEps = 1e-12;
  return offset >= -field.half_width_rad - kEps && offset < field.half_width_rad - kEps;
}

namespace {

// The cells (forward, left) a field's centres can lie in: a box round the sector
// (the robot's centre, its edges' far ends, and where its arc crosses an axis),
// widened by a cell; the whole square of its reach for a field a half turn or wider.
struct CellBox {
  int f0, f1, l0, l1;
};
CellBox SectorBox(const SectorField& field, int reach) {
  if (field.half_width_rad >= std::numbers::pi / 2) return {-reach, reach, -reach, reach};
  const double r = field.range_cells;
  double f_lo = 0, f_hi = 0, l_lo = 0, l_hi = 0;
  auto take = [&](double a) {
    f_lo = std::min(f_lo, r * std::cos(a));
    f_hi = std::max(f_hi, r * std::cos(a));
    l_lo = std::min(l_lo, r * std::sin(a));
    l_hi = std::max(l_hi, r * std::sin(a));
  };
  const double lo = field.bearing_rad - field.half_width_rad;
  const double hi = field.bearing_rad + field.half_width_rad;
  take(lo);
  take(hi);
  for (int k = -4; k <= 4; ++k) {
    const double axis = k * std::numbers::pi / 2;
    if (axis > lo && axis < hi) take(axis);
  }
  auto clamp = [reach](double v) {
    return std::clamp(static_cast<int>(v), -reach, reach);
  };
  return {clamp(std::floor(f_lo) - 1), clamp(std::ceil(f_hi) + 1),
          clamp(std::floor(l_lo) - 1), clamp(std::ceil(l_hi) + 1)};
}

}  // namespace

std::vector<StencilCell> SectorCells(const SectorField& field) {
  std::vector<StencilCell> cells;
  const int reach = static_cast<int>(std::floor(field.range_cells));
  const CellBox box = SectorBox(field, reach);
  for (int f = box.f0; f <= box.f1; ++f) {
    for (int l = box.l0; l <= box.l1; ++l) {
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
