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

TEST(SectorStencil, SectorKCoversBearingsFromKTimes45Degrees) {
  EXPECT_EQ(SectorStencil::SectorOf(1, 0), 0);    // ahead, 0
  EXPECT_EQ(SectorStencil::SectorOf(1, 1), 1);    // front-left, 45
  EXPECT_EQ(SectorStencil::SectorOf(0, 1), 2);    // left, 90
  EXPECT_EQ(SectorStencil::SectorOf(-1, 0), 4);   // behind, 180
  EXPECT_EQ(SectorStencil::SectorOf(0, -1), 6);   // right, 270
  EXPECT_EQ(SectorStencil::SectorOf(1, -1), 7);   // front-right, 315
  EXPECT_EQ(SectorStencil::SectorOf(2, 1), 0);    // 26.6 degrees
  EXPECT_EQ(SectorStencil::SectorOf(1, 2), 1);    // 63.4 degrees
  EXPECT_EQ(SectorStencil::SectorOf(2, -1), 7);   // -26.6
  EXPECT_EQ(SectorStencil::SectorOf(-2, -1), 4);  // 206.6
  EXPECT_EQ(SectorStencil::SectorOf(-1, -2), 5);  // 243.4
}

TEST(SectorStencil, ABorderBearingGoesToTheCounterClockwiseSector) {
  EXPECT_EQ(SectorStencil::SectorOf(7, 7), 1);  // exactly 45
  EXPECT_EQ(SectorStencil::SectorOf(7, 6.999999), 0);
  EXPECT_EQ(SectorStencil::SectorOf(7, 0), 0);  // exactly 0
  EXPECT_EQ(SectorStencil::SectorOf(7, -1e-9), 7);
  EXPECT_EQ(SectorStencil::SectorOf(0, -3), 6);  // exactly 270
  EXPECT_EQ(SectorStencil::SectorOf(-3, 0), 4);  // exactly 180
}

// The cells that decide whether the next move keeps one cell of clearance are at
// most sqrt(5) away. With sector borders on the grid's axes and diagonals no two
// centres of one sector are equally far within range 3 (the first tie is at 5,
// (5, 0) and (4, 3)), so every reading there names its cell.
TEST(SectorStencil, NoTwoCellsOfASectorAreEquallyFarWithinRangeFour) {
  SectorStencil stencil(4.9);
  for (int h = 0; h < 4; ++h) {
    for (int k = 0; k < 8; ++k) {
      const auto cells = stencil.Sector(static_cast<Heading>(h), k);
      for (std::size_t i = 1; i < cells.size(); ++i)
        EXPECT_LT(cells[i - 1].distance, cells[i].distance) << "sector " << k;
    }
  }
  bool tie_at_five = false;
  SectorStencil wider(5);
  const auto s0 = wider.Sector(Heading::kEast, 0);
  for (std::size_t i = 1; i < s0.size(); ++i)
    tie_at_five |= s0[i - 1].distance == 5.0 && s0[i].distance == 5.0;
  EXPECT_TRUE(tie_at_five);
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
  EXPECT_DOUBLE_EQ(*facing_east[0].distance, std::sqrt(5.0));
  EXPECT_FALSE(facing_east[1].distance.has_value());
  const auto facing_north = Sense(g, 3, {20, 20}, Heading::kNorth);
  EXPECT_DOUBLE_EQ(*facing_north[6].distance, std::sqrt(5.0));  // 296.6 degrees
}

TEST(SenseSectors, OutsideTheGridIsSolidAndTheEdgeIsSafe) {
  Grid<std::uint8_t> g = Empty(5);
  const auto r = Sense(g, 10, {2, 2}, Heading::kNorth);
  EXPECT_DOUBLE_EQ(*r[0].distance, 3.0);  // (2, 5) is outside
  EXPECT_DOUBLE_EQ(*r[2].distance, 3.0);
}

}  // namespace
}  // namespace topocover
