#include "topocover/gridworld/world_map.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace topocover {
namespace {

// floor() for a value clamped to [lo - 1, hi + 1] first, so that far-away shapes
// never overflow an int.
int ClampedFloor(double v, int lo, int hi) {
  v = std::clamp(v, static_cast<double>(lo) - 1.0, static_cast<double>(hi) + 1.0);
  return static_cast<int>(std::floor(v));
}

void MarkColumn(int i, double y_lo, double y_hi, bool hi_open, Grid<std::uint8_t>* grid) {
  const int h = grid->height();
  int j_lo = ClampedFloor(y_lo, 0, h);
  int j_hi = ClampedFloor(y_hi, 0, h);
  // The top end is only approached, not reached: an integer y there lies in the
  // cell above, which the segment does not enter in this column.
  if (hi_open && y_hi == std::floor(y_hi) && j_hi > j_lo) --j_hi;
  j_lo = std::max(j_lo, 0);
  j_hi = std::min(j_hi, h - 1);
  for (int j = j_lo; j <= j_hi; ++j) (*grid)(i, j) = 1;
}

}  // namespace

bool RasterOptions::IsValid(std::string* error) const {
  if (!(cell_size_mm > 0.0) || !std::isfinite(cell_size_mm)) {
    if (error) *error = "cell size must be a positive number of millimetres";
    return false;
  }
  return true;
}

void RasterizeLine(const LineShape& line, Grid<std::uint8_t>* grid) {
  double x0 = line.x0, y0 = line.y0, x1 = line.x1, y1 = line.y1;
  if (x0 > x1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  const int w = grid->width();
  if (w == 0 || grid->height() == 0 || x1 < 0.0 || x0 >= w) return;
  if (x0 == x1) {
    MarkColumn(ClampedFloor(x0, 0, w), std::min(y0, y1), std::max(y0, y1), false, grid);
    return;
  }
  const double slope = (y1 - y0) / (x1 - x0);
  const int i_begin = std::max(ClampedFloor(x0, 0, w), 0);
  const int i_end = std::min(ClampedFloor(x1, 0, w), w - 1);
  for (int i = i_begin; i <= i_end; ++i) {
    // The part of the segment inside column i: x in [xa, xb], or [xa, xb) when
    // the segment goes on into column i + 1.
    const double xa = std::max(x0, static_cast<double>(i));
    const double xb = std::min(x1, static_cast<double>(i) + 1.0);
    const bool b_open = x1 >= static_cast<double>(i) + 1.0;
    const double ya = xa == x0 ? y0 : y0 + slope * (xa - x0);
    const double yb = xb == x1 ? y1 : y0 + slope * (xb - x0);
    if (ya <= yb) {
      MarkColumn(i, ya, yb, b_open && ya != yb, grid);
    } else {
      MarkColumn(i, yb, ya, false, grid);
    }
  }
}

void RasterizeCircle(const CircleShape& c, Grid<std::uint8_t>* grid) {
  const int w = grid->width(), h = grid->height();
  const int j_lo = std::max(ClampedFloor(c.cy - c.r - 0.5, 0, h), 0);
  const int j_hi = std::min(ClampedFloor(c.cy + c.r - 0.5, 0, h) + 1, h - 1);
  const int i_lo = std::max(ClampedFloor(c.cx - c.r - 0.5, 0, w), 0);
  const int i_hi = std::min(ClampedFloor(c.cx + c.r - 0.5, 0, w) + 1, w - 1);
  const double r2 = c.r * c.r;
  for (int j = j_lo; j <= j_hi; ++j) {
    const double dy = j + 0.5 - c.cy;
    for (int i = i_lo; i <= i_hi; ++i) {
      const double dx = i + 0.5 - c.cx;
      if (dx * dx + dy * dy <= r2) (*grid)(i, j) = 1;
    }
  }
}

Result<WorldMap> Rasterize(const Environment& env, const RasterOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Error{why, env.source};
  const double scale =
      env.unit == LengthUnit::kMillimetres ? 1.0 / options.cell_size_mm : 1.0;
  const double w_cells = std::ceil(env.width * scale - 1e-9);
  const double h_cells = std::ceil(env.height * scale - 1e-9);
  if (w_cells < 1 || h_cells < 1 || w_cells > kMaxGridSideCells ||
      h_cells > kMaxGridSideCells) {
    return Error{"the grid would be " + std::to_string(static_cast<long long>(w_cells)) +
                     " x " + std::to_string(static_cast<long long>(h_cells)) +
                     " cells; each side must be between 1 and " +
                     std::to_string(kMaxGridSideCells) +
                     " (change the size or the cell size)",
                 env.source, env.size_line};
  }
  WorldMap map;
  map.source = env.source;
  map.obstacle =
      Grid<std::uint8_t>(static_cast<int>(w_cells), static_cast<int>(h_cells), 0);
  for (const Shape& shape : env.shapes) {
    if (const auto* l = std::get_if<LineShape>(&shape)) {
      RasterizeLine({l->x0 * scale, l->y0 * scale, l->x1 * scale, l->y1 * scale},
                    &map.obstacle);
    } else {
      const auto& c = std::get<CircleShape>(shape);
      RasterizeCircle({c.cx * scale, c.cy * scale, c.r * scale}, &map.obstacle);
    }
  }
  if (env.start) {
    const double sx = std::floor(env.start->x * scale);
    const double sy = std::floor(env.start->y * scale);
    if (sx < 0 || sy < 0 || sx >= w_cells || sy >= h_cells) {
      return Error{"start cell (" + std::to_string(static_cast<long long>(sx)) + ", " +
                       std::to_string(static_cast<long long>(sy)) +
                       ") is outside the grid",
                   env.source, env.start_line};
    }
    map.start =
        StartCell{{static_cast<int>(sx), static_cast<int>(sy)}, env.start->heading};
    map.start_line = env.start_line;
  }
  return map;
}

}  // namespace topocover
