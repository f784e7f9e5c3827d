#include "topocover/gridworld/coverage_stats.h"

#include "topocover/environment/environment_format.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

GridWorld Room(std::string_view text) {
  Result<Environment> env = ParseEnvironment(text, "room.env");
  Result<WorldMap> map = Rasterize(*env);
  Result<GridWorld> w = GridWorld::Create(std::move(*map));
  EXPECT_TRUE(w.ok());
  return std::move(*w);
}

// Drives a boustrophedon by hand over a standable rectangle whose south-west cell
// is the start: north along a column, one cell east, south, and so on.
void Zigzag(SimRobot& r, int columns, int rows) {
  for (int c = 0; c < columns; ++c) {
    for (int k = 0; k + 1 < rows; ++k) ASSERT_FALSE(r.Forward(1).bumped);
    if (c + 1 == columns) break;
    const bool north = c % 2 == 0;
    north ? r.TurnRight() : r.TurnLeft();
    ASSERT_FALSE(r.Forward(1).bumped);
    north ? r.TurnRight() : r.TurnLeft();
  }
}

TEST(CoverageStats, PerfectZigzagOfAnEmptyRoomGivesCOneAndLOne) {
  // 12 x 9 grid: standable cells x 2..9, y 2..6 (8 x 5 = 40).
  const GridWorld w = Room("size 12 9\nstart 2 2 N\n");
  SimRobot r(w);
  Zigzag(r, 8, 5);
  const CoverageStats s = ComputeCoverageStats(w, r.visits(), r.counters());
  EXPECT_EQ(s.cells_reachable, 40);
  EXPECT_EQ(s.covered, 40);
  EXPECT_EQ(s.once, 40);
  EXPECT_EQ(s.never + s.twice + s.more, 0);
  EXPECT_DOUBLE_EQ(s.metrics.coverage, 1.0);
  EXPECT_DOUBLE_EQ(s.metrics.path_length, 39.0);
  EXPECT_DOUBLE_EQ(s.metrics.minimal_path_length, 39.0);
  EXPECT_DOUBLE_EQ(*s.metrics.l0, 1.0);
  EXPECT_DOUBLE_EQ(*s.metrics.l, 1.0);
  EXPECT_EQ(s.turns, 14);
  EXPECT_EQ(s.bumps, 0);
  EXPECT_EQ(s.steps, 39 + 14);
}

TEST(CoverageStats, RepeatsAndMissesAreCountedByVisitCount) {
  const GridWorld w = Room("size 12 9\nstart 2 2 N\n");
  SimRobot r(w);
  r.Forward(1);  // (2,3)
  r.TurnLeft();
  r.TurnLeft();
  r.Forward(1);  // (2,2) twice
  r.TurnLeft();
  r.TurnLeft();
  r.Forward(1);   // (2,3) twice
  r.Forward(1);   // (2,4) once
  r.Forward(10);  // bump at the top after (2,5), (2,6)
  r.TurnLeft();
  r.TurnLeft();
  r.Forward(4);  // (2,5) .. (2,2): (2,2) three times, (2,3) three, (2,4) twice...
  const CoverageStats s = ComputeCoverageStats(w, r.visits(), r.counters());
  EXPECT_EQ(s.cells_reachable, 40);
  EXPECT_EQ(s.covered, 5);
  EXPECT_EQ(s.never, 35);
  EXPECT_EQ(s.once, 1);   // (2,6)
  EXPECT_EQ(s.twice, 2);  // (2,4), (2,5)
  EXPECT_EQ(s.more, 2);   // (2,2), (2,3)
  EXPECT_EQ(s.bumps, 1);
  EXPECT_DOUBLE_EQ(s.metrics.coverage, 5.0 / 40.0);
  EXPECT_DOUBLE_EQ(s.metrics.path_length, 10.0);
  EXPECT_DOUBLE_EQ(*s.metrics.l, 10.0 / (5.0 / 40.0 * 39.0));
}

TEST(CoverageStats, UnreachableCellsDoNotCount) {
  const GridWorld w = Room("size 11 8\nline 5.5 0 5.5 8\nstart 2 2 N\n");
  SimRobot r(w);
  const CoverageStats s = ComputeCoverageStats(w, r.visits(), r.counters());
  EXPECT_EQ(s.cells_reachable, 8);
  EXPECT_EQ(s.covered, 1);
  EXPECT_EQ(s.covered + s.never, s.cells_reachable);
}

}  // namespace
}  // namespace topocover
