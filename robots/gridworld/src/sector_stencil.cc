#include "topocover/gridworld/sector_stencil.h"

#include "topocover/core/geometry.h"
#include "topocover/core/sensor_stencil.h"

#include <algorithm>
#include <cmath>

namespace topocover {

namespace {

SectorField Field(int sector, double range_cells) {
  return {WrapAngle(DegToRad(45.0 * sector + 22.5)), DegToRad(22.5), range_cells};
}

}  // namespace

int SectorStencil::SectorOf(double forward, double left) {
  for (int k = 0; k < kGridSensorCount; ++k) {
    if (InSector(Field(k, 0.0), forward, left)) return k;
  }
  return 0;  // unreachable: the sectors tile the circle
}

SectorStencil::SectorStencil(double range_cells)
    : range_(range_cells), reach_(static_cast<int>(std::floor(range_cells))) {
  for (int h = 0; h < 4; ++h) {
    const CellIndex fwd = HeadingStep(static_cast<Heading>(h));
    const CellIndex lft = HeadingStep(TurnedLeft(static_cast<Heading>(h)));
    for (int k = 0; k < kGridSensorCount; ++k) {
      for (const StencilCell& c : SectorCells(Field(k, range_cells))) {
        entries_[h][k].push_back({c.forward * fwd.i + c.left * lft.i,
                                  c.forward * fwd.j + c.left * lft.j, c.distance});
      }
    }
  }
}

std::vector<RangeSensorSpec> SectorStencil::Specs() const {
  std::vector<RangeSensorSpec> specs;
  for (int k = 0; k < kGridSensorCount; ++k) {
    const SectorField f = Field(k, range_);
    specs.push_back({f.bearing_rad, f.half_width_rad, f.range_cells});
  }
  return specs;
}

void SenseSectors(const Grid<std::uint8_t>& obstacle, const SectorStencil& stencil,
                  CellIndex cell, Heading heading, std::vector<RangeReading>* readings) {
  readings->resize(kGridSensorCount);
  const int w = obstacle.width(), h = obstacle.height();
  const int reach = stencil.reach();
  const bool interior = cell.i - reach >= 0 && cell.j - reach >= 0 &&
                        cell.i + reach < w && cell.j + reach < h;
  const std::uint8_t* data = obstacle.data().data();
  const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(cell.j) * w + cell.i;
  for (int k = 0; k < kGridSensorCount; ++k) {
    std::optional<double> nearest;
    for (const StencilEntry& e : stencil.Sector(heading, k)) {
      bool hit;
      if (interior) {
        hit = data[base + static_cast<std::ptrdiff_t>(e.dy) * w + e.dx] != 0;
      } else {
        const int i = cell.i + e.dx, j = cell.j + e.dy;
        hit = !obstacle.Contains(i, j) || obstacle(i, j) != 0;
      }
      if (hit) {
        nearest = e.distance;
        break;
      }
    }
    (*readings)[k].distance = nearest;
  }
}

}  // namespace topocover
