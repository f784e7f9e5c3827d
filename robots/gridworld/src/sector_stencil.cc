#include "topocover/gridworld/sector_stencil.h"

#include <algorithm>
#include <cmath>

#include "topocover/core/geometry.h"

namespace topocover {


int SectorStencil::SectorOf(double forward, double left) {
  const double bearing_deg = RadToDeg(std::atan2(left, forward));  // (-180, 180]
  int k = static_cast<int>(std::floor((bearing_deg + 22.5) / 45.0));
  return ((k % kGridSensorCount) + kGridSensorCount) % kGridSensorCount;
}

SectorStencil::SectorStencil(double range_cells)
    : range_(range_cells), reach_(static_cast<int>(std::floor(range_cells))) {
  for (int h = 0; h < 4; ++h) {
    const CellIndex fwd = HeadingStep(static_cast<Heading>(h));
    const CellIndex lft = HeadingStep(TurnedLeft(static_cast<Heading>(h)));
    for (int f = -reach_; f <= reach_; ++f) {
      for (int l = -reach_; l <= reach_; ++l) {
        if (f == 0 && l == 0) continue;
        const double d = std::sqrt(static_cast<double>(f * f + l * l));
        if (d > range_cells) continue;
        const int dx = f * fwd.i + l * lft.i;
        const int dy = f * fwd.j + l * lft.j;
        entries_[h][SectorOf(f, l)].push_back({dx, dy, d});
      }
    }
    for (auto& sector : entries_[h]) {
      std::stable_sort(sector.begin(), sector.end(),
                       [](const StencilEntry& a, const StencilEntry& b) {
                         return a.distance < b.distance;
                       });
    }
  }
}

std::vector<RangeSensorSpec> SectorStencil::Specs() const {
  std::vector<RangeSensorSpec> specs;
  for (int k = 0; k < kGridSensorCount; ++k) {
    specs.push_back({WrapAngle(DegToRad(45.0 * k)), DegToRad(22.5), range_});
  }
  return specs;
}

void SenseSectors(const Grid<std::uint8_t>& obstacle, const SectorStencil& stencil,
                  CellIndex cell, Heading heading, std::vector<RangeReading>* readings) {
  readings->resize(kGridSensorCount);
  const int w = obstacle.width(), h = obstacle.height();
  const int reach = stencil.reach();
  const bool interior = cell.i - reach >= 0 && cell.j - reach >= 0 && cell.i + reach < w &&
                        cell.j + reach < h;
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
