#include "topocover/environment/environment_format.h"
#include "topocover/gridworld/world_map.h"

#include <gtest/gtest.h>

#include <set>

namespace topocover {
namespace {

std::set<CellIndex> Marked(const Grid<std::uint8_t>& g) {
  std::set<CellIndex> cells;
  for (int j = 0; j < g.height(); ++j) {
    for (int i = 0; i < g.width(); ++i) {
      if (g(i, j)) cells.insert({i, j});
    }
  }
  return cells;
}

std::set<CellIndex> Line(double x0, double y0, double x1, double y1, int side = 10) {
  Grid<std::uint8_t> g(side, side, 0);
  RasterizeLine({x0, y0, x1, y1}, &g);
  return Marked(g);
}

TEST(RasterizeLine, HorizontalInsideOneRow) {
  EXPECT_EQ(Line(1.5, 2.5, 4.5, 2.5),
            (std::set<CellIndex>{{1, 2}, {2, 2}, {3, 2}, {4, 2}}));
}

TEST(RasterizeLine, VerticalInsideOneColumn) {
  EXPECT_EQ(Line(3.2, 1.0, 3.2, 3.0), (std::set<CellIndex>{{3, 1}, {3, 2}, {3, 3}}));
}

TEST(RasterizeLine, DiagonalThroughCornersTouchesOnlyTheDiagonal) {
  // From (1,1) to (4,4): each cell corner it crosses belongs to the cell above-right.
  EXPECT_EQ(Line(1, 1, 4, 4), (std::set<CellIndex>{{1, 1}, {2, 2}, {3, 3}, {4, 4}}));
  // The same segment given backwards marks the same cells.
  EXPECT_EQ(Line(4, 4, 1, 1), Line(1, 1, 4, 4));
}

TEST(RasterizeLine, ShallowSlopeCrossesRowsWhereItShould) {
  // Slope 1/2 from (0.5, 0.5): per column the y range is [0.5, 0.75), [0.75, 1.25),
  // [1.25, 1.75), [1.75, 2.25), [2.25, 2.5].
  EXPECT_EQ(
      Line(0.5, 0.5, 4.5, 2.5),
      (std::set<CellIndex>{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}, {3, 2}, {4, 2}}));
}

TEST(RasterizeLine, SteepDescendingLine) {
  // From (2.5, 5.5) to (3.5, 0.5): x = 3 at y = 3, so column 2 holds rows 3..5 and
  // column 3 rows 0..3.
  EXPECT_EQ(
      Line(2.5, 5.5, 3.5, 0.5),
      (std::set<CellIndex>{{2, 3}, {2, 4}, {2, 5}, {3, 0}, {3, 1}, {3, 2}, {3, 3}}));
}

TEST(RasterizeLine, AlongAGridLineMarksTheCellsAboveIt) {
  // y = 2 exactly lies in row 2 ([2, 3)).
  EXPECT_EQ(Line(1, 2, 3, 2), (std::set<CellIndex>{{1, 2}, {2, 2}, {3, 2}}));
}

TEST(RasterizeLine, APointMarksOneCell) {
  EXPECT_EQ(Line(5.5, 5.5, 5.5, 5.5), (std::set<CellIndex>{{5, 5}}));
}

TEST(RasterizeLine, ClippedAtTheGridAndFarAwayIsHarmless) {
  EXPECT_EQ(Line(-5, 1.5, 2.5, 1.5, 4), (std::set<CellIndex>{{0, 1}, {1, 1}, {2, 1}}));
  EXPECT_TRUE(Line(-1e300, 1e300, -1e299, 1e300).empty());
  EXPECT_EQ(Line(1.5, -1e9, 1.5, 1e9, 4).size(), 4u);
}

TEST(RasterizeCircle, CellsWhoseCentreIsWithinTheRadius) {
  Grid<std::uint8_t> g(10, 10, 0);
  RasterizeCircle({5, 5, 1}, &g);
  // Centres at distance sqrt(0.5) ~ 0.71 from (5, 5): the four cells around it.
  EXPECT_EQ(Marked(g), (std::set<CellIndex>{{4, 4}, {4, 5}, {5, 4}, {5, 5}}));
  Grid<std::uint8_t> h(10, 10, 0);
  RasterizeCircle({5.5, 5.5, 1}, &h);
  // A cell centre: itself and its four edge neighbours at exactly distance 1.
  EXPECT_EQ(Marked(h), (std::set<CellIndex>{{5, 5}, {4, 5}, {6, 5}, {5, 4}, {5, 6}}));
}

TEST(RasterizeCircle, ZeroRadiusOnACentreMarksThatCell) {
  Grid<std::uint8_t> g(10, 10, 0);
  RasterizeCircle({2.5, 7.5, 0}, &g);
  EXPECT_EQ(Marked(g), (std::set<CellIndex>{{2, 7}}));
}

TEST(RasterizeCircle, ClippedAtTheGrid) {
  Grid<std::uint8_t> g(4, 4, 0);
  RasterizeCircle({0, 0, 1.2}, &g);
  EXPECT_EQ(Marked(g), (std::set<CellIndex>{{0, 0}}));
}

TEST(Rasterize, MillimetreEnvironmentsUseTheCellSize) {
  Result<Environment> env = ParseEnvironment(
      "units mm\nsize 550 275\nline 0 137.5 550 137.5\nstart 110 60 E\n", "arena.env");
  ASSERT_TRUE(env.ok()) << env.error().ToString();
  Result<WorldMap> map = Rasterize(*env, RasterOptions{55.0});
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_EQ(map->obstacle.width(), 10);
  EXPECT_EQ(map->obstacle.height(), 5);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(map->obstacle(i, 2));
  EXPECT_EQ(map->start->cell, (CellIndex{2, 1}));
  EXPECT_EQ(map->start->heading, Heading::kEast);
}

TEST(Rasterize, TooLargeAfterScalingNamesTheSizeLine) {
  Result<Environment> env = ParseEnvironment("units mm\n\nsize 2000000 100\n", "big.env");
  ASSERT_TRUE(env.ok());
  Result<WorldMap> map = Rasterize(*env, RasterOptions{55.0});
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.error().line, 3);
  EXPECT_NE(map.error().message.find("between 1 and 20000"), std::string::npos);
}

TEST(Rasterize, StartOutsideTheGridNamesItsLine) {
  Result<Environment> env = ParseEnvironment("size 10 10\nstart 12 3 N\n", "s.env");
  ASSERT_TRUE(env.ok());
  Result<WorldMap> map = Rasterize(*env);
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.error().ToString(), "s.env:2: start cell (12, 3) is outside the grid");
}

TEST(Rasterize, RejectsABadCellSize) {
  Result<Environment> env = ParseEnvironment("size 10 10\n", "s.env");
  ASSERT_TRUE(env.ok());
  EXPECT_FALSE(Rasterize(*env, RasterOptions{0.0}).ok());
  EXPECT_FALSE(Rasterize(*env, RasterOptions{-1.0}).ok());
}

}  // namespace
}  // namespace topocover
