#include "topocover/core/sensor_stencil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace topocover {
namespace {

// The definition itself: every centre of the square of the field's reach tested.
std::vector<StencilCell> EveryCentreTested(const SectorField& field) {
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

TEST(SectorCells, AreEveryCentreInTheSectorInTheSameOrder) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> bearing(-4, 4), width(0.001, 3.2), range(1, 40);
  for (int k = 0; k < 400; ++k) {
    const SectorField field{bearing(rng), k % 4 == 0 ? 0.004 : width(rng), range(rng)};
    const std::vector<StencilCell> got = SectorCells(field),
                                   want = EveryCentreTested(field);
    ASSERT_EQ(got.size(), want.size()) << k;
    for (std::size_t c = 0; c < got.size(); ++c) {
      EXPECT_EQ(got[c].forward, want[c].forward) << k;
      EXPECT_EQ(got[c].left, want[c].left) << k;
    }
  }
  // The grid's eight sectors, exactly on their edges.
  for (int s = 0; s < 8; ++s) {
    const SectorField field{(45.0 * s + 22.5) * std::numbers::pi / 180,
                            22.5 * std::numbers::pi / 180, 10};
    EXPECT_EQ(SectorCells(field).size(), EveryCentreTested(field).size()) << s;
  }
}

TEST(FieldCells, ANarrowBeamNamesTheCellsItCrosses) {
  // A beam a tenth of a degree wide at 30 degrees, 6 cells: it passes between most
  // centres; the cells its line crosses are named all the same.
  const SectorField beam{std::numbers::pi / 6, 0.0009, 6};
  EXPECT_LT(SectorCells(beam).size(), 3u);
  const std::vector<StencilCell> cells = FieldCells(beam);
  for (double t = 0.6; t <= 6; t += 0.05) {
    const int f = static_cast<int>(std::lround(t * std::cos(std::numbers::pi / 6)));
    const int l = static_cast<int>(std::lround(t * std::sin(std::numbers::pi / 6)));
    if ((f == 0 && l == 0) || std::hypot(f, l) > 6) continue;
    EXPECT_TRUE(
        std::any_of(cells.begin(), cells.end(),
                    [&](const StencilCell& c) { return c.forward == f && c.left == l; }))
        << f << " " << l;
  }
  // A wide field is its sector.
  const SectorField wide{0, 0.4, 8};
  EXPECT_EQ(FieldCells(wide).size(), SectorCells(wide).size());
}

}  // namespace
}  // namespace topocover
