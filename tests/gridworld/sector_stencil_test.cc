#include "topocover/gridworld/sector_stencil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace topocover {
namespace {

Grid<std::uint8_t> Empty(int side) { return Grid<std::uint8_t>(side, side, 0); }

std::vector<RangeReading> Sense(const Grid<std::uint8_t>& g, double range, CellIndex at,
                                Heading h) {
  SectorStencil stencil(range);
  std::vector<RangeReading> r;
  SenseSectors(g, stencil, at, h, &r);
  return r;
}

TEST(SectorStencil, SectorsAreFortyFiveDegreesCounterClockwise) {
  EXPECT_EQ(SectorStencil::SectorOf(1, 0), 0);    // ahead
  EXPECT_EQ(SectorStencil::SectorOf(1, 1), 1);    // front-left, 45
  EXPECT_EQ(SectorStencil::SectorOf(0, 1), 2);    // left, 90
  EXPECT_EQ(SectorStencil::SectorOf(-1, 0), 4);   // behind, 180
  EXPECT_EQ(SectorStencil::SectorOf(0, -1), 6);   // right, -90
  EXPECT_EQ(SectorStencil::SectorOf(1, -1), 7);   // front-right, -45
  EXPECT_EQ(SectorStencil::SectorOf(5, 2), 0);    // 21.8 degrees
  EXPECT_EQ(SectorStencil::SectorOf(12, 5), 1);   // 22.6 degrees
  EXPECT_EQ(SectorStencil::SectorOf(5, -2), 0);   // -21.8
  EXPECT_EQ(SectorStencil::SectorOf(12, -5), 7);  // -22.6
}

TEST(SectorStencil, ABorderBearingGoesToTheCounterClockwiseSector) {
  const double t = std::tan(22.5 * std::numbers::pi / 180.0);
  EXPECT_EQ(SectorStencil::SectorOf(1.0, t), 1);
  EXPECT_EQ(SectorStencil::SectorOf(1.0, -t * 1.000001), 7);
}

TEST(SectorStencil, SectorsTileTheDiscWithNoOverlapAndNoGap) {
  const double range = 10;
  SectorStencil stencil(range);
  for (int h = 0; h < 4; ++h) {
    std::set<std::pair<int, int>> seen;
    std::size_t total = 0;
    for (int k = 0; k < 8; ++k) {
      for (const StencilEntry& e : stencil.Sector(static_cast<Heading>(h), k)) {
        seen.insert({e.dx, e.dy});
        ++total;
        EXPECT_LE(e.distance, range);
      }
    }
    EXPECT_EQ(seen.size(), total);  // no cell in two sectors
    std::size_t in_disc = 0;
    for (int dx = -10; dx <= 10; ++dx) {
      for (int dy = -10; dy <= 10; ++dy)
        in_disc += (dx || dy) && dx * dx + dy * dy <= 100;
    }
    EXPECT_EQ(total, in_disc);  // every cell of the disc in some sector
  }
}

TEST(SenseSectors, ReportsTheNearestObstacleCentreDistancePerSector) {
  Grid<std::uint8_t> g = Empty(40);
  const CellIndex robot{20, 20};
  g(20, 23) = 1;  // 3 cells north
  g(20, 26) = 1;  // farther north, hidden by nearest-first
  g(24, 20) = 1;  // 4 east
  g(17, 17) = 1;  // south-west diagonal, 3 sqrt 2
  const auto facing_north = Sense(g, 10, robot, Heading::kNorth);
  EXPECT_DOUBLE_EQ(*facing_north[0].distance, 3.0);
  EXPECT_DOUBLE_EQ(*facing_north[6].distance, 4.0);  // east is to the right
  EXPECT_DOUBLE_EQ(*facing_north[3].distance, 3.0 * std::sqrt(2.0));
  EXPECT_FALSE(facing_north[1].distance.has_value());
  EXPECT_FALSE(facing_north[2].distance.has_value());
  EXPECT_FALSE(facing_north[4].distance.has_value());
  const auto facing_east = Sense(g, 10, robot, Heading::kEast);
  EXPECT_DOUBLE_EQ(*facing_east[0].distance, 4.0);
  EXPECT_DOUBLE_EQ(*facing_east[2].distance, 3.0);  // north is to the left
  EXPECT_DOUBLE_EQ(*facing_east[5].distance, 3.0 * std::sqrt(2.0));
}

TEST(SenseSectors, RangeIsInclusiveAndLimiting) {
  Grid<std::uint8_t> g = Empty(40);
  g(20, 30) = 1;  // exactly 10 north
  EXPECT_DOUBLE_EQ(*Sense(g, 10, {20, 20}, Heading::kNorth)[0].distance, 10.0);
  EXPECT_FALSE(Sense(g, 9.5, {20, 20}, Heading::kNorth)[0].distance.has_value());
  EXPECT_FALSE(Sense(g, 3, {20, 20}, Heading::kNorth)[0].distance.has_value());
}

TEST(SenseSectors, OffsetCellsFallInTheSectorOfTheirBearing) {
  Grid<std::uint8_t> g = Empty(40);
  g(22, 21) = 1;  // east 2, north 1: bearing 26.6 degrees left of east
  const auto facing_east = Sense(g, 3, {20, 20}, Heading::kEast);
  EXPECT_DOUBLE_EQ(*facing_east[1].distance, std::sqrt(5.0));
  EXPECT_FALSE(facing_east[0].distance.has_value());
}

TEST(SenseSectors, OutsideTheGridIsSolidAndTheEdgeIsSafe) {
  Grid<std::uint8_t> g = Empty(5);
  const auto r = Sense(g, 10, {2, 2}, Heading::kNorth);
  EXPECT_DOUBLE_EQ(*r[0].distance, 3.0);  // (2, 5) is outside
  EXPECT_DOUBLE_EQ(*r[2].distance, 3.0);
}

}  // namespace
}  // namespace topocover
