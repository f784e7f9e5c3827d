#include "topocover/controller/safe_path.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

FreeSpaceBelief Open(int lo, int hi) {
  FreeSpaceBeliefOptions o;
  o.clearance_cells = 0;
  FreeSpaceBelief b(RobotDescription{}, o);
  for (int u = lo; u <= hi; ++u) {
    for (int v = lo; v <= hi; ++v) b.SetState({u, v}, CellState::kFree);
  }
  return b;
}

TEST(SafePath, StraightWhenNothingIsInTheWay) {
  const FreeSpaceBelief b = Open(0, 9);
  const auto path = SafePath(b, {0, 0}, 0, {5, 0});
  ASSERT_TRUE(path);
  EXPECT_EQ(path->size(), 5u);
  EXPECT_EQ(path->back(), (CellIndex{5, 0}));
}

TEST(SafePath, GoesAroundAWallWithTheFewestMovesThenTurns) {
  FreeSpaceBelief b = Open(0, 9);
  for (int v = 0; v <= 7; ++v) b.SetState({4, v}, CellState::kObstacle);
  const auto path = SafePath(b, {0, 0}, 0, {8, 0});
  ASSERT_TRUE(path);
  EXPECT_EQ(path->size(), 8u + 2u * 8u);  // up to v = 8, across, back down
  int turns = 0;
  CellIndex prev{0, 0};
  int dir = 0;
  for (const CellIndex& c : *path) {
    const int d = c.i > prev.i ? 0 : c.j > prev.j ? 1 : c.i < prev.i ? 2 : 3;
    turns += d != dir;
    dir = d;
    prev = c;
  }
  EXPECT_LE(turns, 4);
}

TEST(SafePath, NoneWhenTheGoalIsWalledOff) {
  FreeSpaceBelief b = Open(0, 9);
  for (int v = 0; v <= 9; ++v) b.SetState({4, v}, CellState::kObstacle);
  EXPECT_FALSE(SafePath(b, {0, 0}, 0, {8, 0}));
  EXPECT_FALSE(SafePath(b, {0, 0}, 0, {50, 50}));  // unknown is not safe
}

}  // namespace
}  // namespace topocover
