#include "topocover/gridworld/grid_world.h"

#include "topocover/environment/environment_format.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

GridWorld World(std::string_view text) {
  Result<Environment> env = ParseEnvironment(text, "test.env");
  EXPECT_TRUE(env.ok()) << env.error().ToString();
  Result<WorldMap> map = Rasterize(*env);
  EXPECT_TRUE(map.ok()) << map.error().ToString();
  Result<GridWorld> world = GridWorld::Create(std::move(*map));
  EXPECT_TRUE(world.ok()) << world.error().ToString();
  return std::move(*world);
}

TEST(GridWorld, BorderCellsAreAlwaysObstacles) {
  const GridWorld w = World("size 6 5\n");
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(w.IsObstacle({i, 0}));
    EXPECT_TRUE(w.IsObstacle({i, 4}));
  }
  for (int j = 0; j < 5; ++j) {
    EXPECT_TRUE(w.IsObstacle({0, j}));
    EXPECT_TRUE(w.IsObstacle({5, j}));
  }
  EXPECT_FALSE(w.IsObstacle({2, 2}));
  EXPECT_TRUE(w.IsObstacle({-1, 2}));  // outside is solid
}

TEST(GridWorld, ClearanceRuleNeedsAllEightNeighboursFree) {
  // 7 x 7 room: free interior 1..5; standable 2..4 with one obstacle at (3, 5)'s
  // neighbourhood removed by a circle on (4.5, 4.5) r 0 -> cell (4, 4).
  const GridWorld w = World("size 7 7\ncircle 4.5 4.5 0\n");
  EXPECT_TRUE(w.IsObstacle({4, 4}));
  EXPECT_TRUE(w.IsStandable({2, 2}));
  EXPECT_FALSE(w.IsStandable({3, 3}));  // diagonal neighbour (4, 4) is an obstacle
  EXPECT_FALSE(w.IsStandable({4, 3}));
  EXPECT_FALSE(w.IsStandable({1, 3}));  // next to the border
  EXPECT_TRUE(w.IsStandable({2, 4}));
  EXPECT_FALSE(w.IsStandable({4, 4}));  // an obstacle itself
}

TEST(GridWorld, ACorridorThreeCellsWideIsPassableTwoIsNot) {
  // Walls at rows 1 and 5 leave rows 2..4 free: only row 3 is standable.
  const GridWorld three = World("size 12 7\nline 0 1.5 12 1.5\nline 0 5.5 12 5.5\n");
  int standable_three = 0;
  for (int i = 0; i < 12; ++i) standable_three += three.IsStandable({i, 3});
  EXPECT_EQ(standable_three, 12 - 4);
  const GridWorld two = World("size 12 9\nline 0 1.5 12 1.5\nline 0 4.5 12 4.5\n");
  for (int i = 0; i < 12; ++i) {
    for (int j = 2; j <= 3; ++j) EXPECT_FALSE(two.IsStandable({i, j}));
  }
}

TEST(GridWorld, DefaultStartIsSouthernmostThenWesternmostFacingNorth) {
  const GridWorld w = World("size 10 10\nline 0 2 3 2\n");
  // Row 1 touches the border, so row 2 is the southernmost that can be stood on;
  // cells 0..3 of row 2 are the line, (4, 2) touches it, (5, 2) is clear.
  EXPECT_EQ(w.start().cell, (CellIndex{5, 2}));
  EXPECT_EQ(w.start().heading, Heading::kNorth);
}

TEST(GridWorld, StartOnACellWithoutClearanceNamesTheLine) {
  Result<Environment> env =
      ParseEnvironment("size 10 10\n\nstart 1 1 E\n", "bad_start.env");
  ASSERT_TRUE(env.ok());
  Result<WorldMap> map = Rasterize(*env);
  ASSERT_TRUE(map.ok());
  Result<GridWorld> world = GridWorld::Create(std::move(*map));
  ASSERT_FALSE(world.ok());
  EXPECT_EQ(world.error().source, "bad_start.env");
  EXPECT_EQ(world.error().line, 3);
  EXPECT_NE(world.error().message.find("(1, 1)"), std::string::npos);
}

TEST(GridWorld, AWorldWithNowhereToStandIsAnError) {
  Result<Environment> env = ParseEnvironment("size 4 4\n", "tiny.env");
  ASSERT_TRUE(env.ok());
  Result<WorldMap> map = Rasterize(*env);
  ASSERT_TRUE(map.ok());
  EXPECT_FALSE(GridWorld::Create(std::move(*map)).ok());
}

TEST(GridWorld, ReachableIsTheFourConnectedComponentOfTheStart) {
  // A wall across the room at x = 5 leaves two components.
  const GridWorld w = World("size 11 8\nline 5.5 0 5.5 8\nstart 2 2 N\n");
  const Grid<std::uint8_t> reach = w.ReachableFrom(w.start().cell);
  int count = 0;
  for (auto v : reach.data()) count += v;
  // Standable west of the wall: x 2..3, y 2..5.
  EXPECT_EQ(count, 2 * 4);
  EXPECT_TRUE(reach(3, 5));
  EXPECT_FALSE(reach(7, 3));
  EXPECT_TRUE(w.IsStandable({7, 3}));
}

TEST(GridWorld, DiagonalGapsDoNotConnect) {
  // Two standable cells touching only at a corner are not 4-connected.
  Grid<std::uint8_t> obstacle(9, 9, 1);
  for (int j = 1; j <= 3; ++j)
    for (int i = 1; i <= 3; ++i) obstacle(i, j) = 0;
  for (int j = 3; j <= 5; ++j)
    for (int i = 3; i <= 5; ++i) obstacle(i, j) = 0;
  WorldMap map;
  map.obstacle = obstacle;
  map.start = StartCell{{2, 2}, Heading::kNorth};
  Result<GridWorld> w = GridWorld::Create(std::move(map));
  ASSERT_TRUE(w.ok());
  EXPECT_TRUE(w->IsStandable({4, 4}));
  EXPECT_FALSE(w->ReachableFrom({2, 2})(4, 4));
}

}  // namespace
}  // namespace topocover
