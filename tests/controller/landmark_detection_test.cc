#include "topocover/controller/landmark_detection.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

// A hand-built scene: '.' free and visited, 'o' free not visited, '#' obstacle;
// rows are u from top (largest) to bottom, columns v from left (smallest). Every
// cell outside the drawing is an obstacle.
FreeSpaceBelief Scene(const std::vector<std::string>& rows, int v0 = 0) {
  FreeSpaceBeliefOptions o;
  o.clearance_cells = 0;  // cells, not bodies: the scene is drawn in standable cells
  FreeSpaceBelief b(RobotDescription{}, o);
  const int h = static_cast<int>(rows.size());
  for (int r = -1; r <= h; ++r) {
    for (int c = -1; c <= static_cast<int>(rows[0].size()); ++c) {
      const CellIndex cell{h - 1 - r, v0 + c};
      const bool inside =
          r >= 0 && r < h && c >= 0 && c < static_cast<int>(rows[0].size());
      const char ch = inside ? rows[r][c] : '#';
      b.SetState(cell, ch == '#' ? CellState::kObstacle : CellState::kFree);
      if (ch == '.') b.AddVisit(cell);
    }
  }
  return b;
}

TEST(LandmarkDetection, AnObstacleInTheMiddleOfTheNextStripIsASplit) {
  // Column 0 is covered (u 0..6); column 1 has an obstacle at u 3.
  const FreeSpaceBelief b = Scene({".o", ".o", ".o", ".#", ".o", ".o", ".o"});
  const StripTopology t = AnalyseStrip(b, {0, 0, 6}, +1, 6);
  ASSERT_EQ(t.sweep_side.size(), 2u);
  EXPECT_TRUE(t.split);
  EXPECT_FALSE(t.merge);
  ASSERT_TRUE(t.continuation);
  EXPECT_EQ(t.sweep_side[*t.continuation],
            (CellRun{1, 4, 6}));  // nearest the robot at u 6
}

TEST(LandmarkDetection, TwoSegmentsJoiningIsAMerge) {
  // Column 0 has two segments (u 0..2 covered, u 4..6 not), column 1 one long one.
  const FreeSpaceBelief b = Scene({"oo", "oo", "oo", "#o", ".o", ".o", ".o"});
  const StripTopology t = AnalyseStrip(b, {0, 0, 2}, +1, 2);
  ASSERT_EQ(t.sweep_side.size(), 1u);
  EXPECT_TRUE(t.merge);
  EXPECT_FALSE(t.split);
  EXPECT_EQ(t.sweep_side[0], (CellRun{1, 0, 6}));
}

TEST(LandmarkDetection, AWideningCellIsNoEvent) {
  // Column 1 is longer than column 0 where column 0 is blocked: not a merge.
  const FreeSpaceBelief b = Scene({"#o", "#o", ".o", ".o", ".o"});
  const StripTopology t = AnalyseStrip(b, {0, 0, 2}, +1, 2);
  ASSERT_EQ(t.sweep_side.size(), 1u);
  EXPECT_FALSE(t.merge);
  EXPECT_FALSE(t.split);
  EXPECT_EQ(t.sweep_side[0], (CellRun{1, 0, 4}));
}

TEST(LandmarkDetection, UncoveredCellsBehindTheStripAreReported) {
  const FreeSpaceBelief b = Scene({"o.o", "#.o", "..o"}, -1);
  const StripTopology t = AnalyseStrip(b, {0, 0, 2}, +1, 0);
  ASSERT_EQ(t.back_side.size(), 1u);
  EXPECT_EQ(t.back_side[0], (CellRun{-1, 2, 2}));
  EXPECT_EQ(t.sweep_side.size(), 1u);
}

TEST(LandmarkDetection, NothingBesideTheStripEndsTheCell) {
  const FreeSpaceBelief b = Scene({".#", ".#", ".#"});
  const StripTopology t = AnalyseStrip(b, {0, 0, 2}, +1, 2);
  EXPECT_TRUE(t.sweep_side.empty());
  EXPECT_FALSE(t.continuation);
}

TEST(LandmarkDetection, RunThroughFindsTheMaximalRun) {
  const FreeSpaceBelief b = Scene({"o", "o", "#", "o", "o", "o"});
  EXPECT_EQ(RunThrough(b, 0, 1), (CellRun{0, 0, 2}));
  EXPECT_EQ(RunThrough(b, 0, 5), (CellRun{0, 4, 5}));
  EXPECT_FALSE(RunThrough(b, 0, 3));
}

}  // namespace
}  // namespace topocover
