// Coverage over the course of a run, on runs made by hand whose answers are counted
// here: a perfect zigzag (no transit, no repeats, C linear in time) and a run that
// doubles back.
#include "topocover/core/coverage_timeline.h"

#include <gtest/gtest.h>

#include <vector>

namespace topocover {
namespace {

using Cells = std::vector<std::size_t>;

// A 4 x 3 grid, cells i + 4 j; a zigzag through all 12, one cell a step.
Cells Zigzag() { return {0, 1, 2, 3, 7, 6, 5, 4, 8, 9, 10, 11}; }

TEST(CoverageTimeline, APerfectZigzagHasNoTransitNoRepeatsAndALinearCurve) {
  const Cells order = Zigzag();
  CoverageTimeline t(12, 12, 0.0, Cells{order[0]});
  for (std::size_t k = 1; k < order.size(); ++k)
    t.AddMove(static_cast<double>(k), 1.0, Cells{order[k]});
  const RunCoverage r = t.Summary();
  EXPECT_EQ(r.path_length, 11.0);
  EXPECT_EQ(r.productive_path, 11.0);
  EXPECT_EQ(r.transit_path, 0.0);
  EXPECT_EQ(r.once, 12);
  EXPECT_EQ(r.twice + r.more, 0);
  EXPECT_EQ(r.overlap_ratio, 0.0);
  ASSERT_EQ(r.curve.size(), 12u);
  for (std::size_t k = 0; k < r.curve.size(); ++k) {
    EXPECT_EQ(r.curve[k].first, static_cast<double>(k));
    EXPECT_DOUBLE_EQ(r.curve[k].second, (k + 1) / 12.0);
  }
  // 50% of 12 cells is 6 cells, reached at step 5; 90% (10.8) at 11 cells, step 10;
  // 95% and 99% at all 12, step 11.
  EXPECT_EQ(r.time_to_coverable[0], 5.0);
  EXPECT_EQ(r.time_to_coverable[1], 10.0);
  EXPECT_EQ(r.time_to_coverable[2], 11.0);
  EXPECT_EQ(r.time_to_coverable[3], 11.0);
  EXPECT_EQ(r.time_to_final, r.time_to_coverable);  // the final C is 100%
}

TEST(CoverageTimeline, ARunThatDoublesBackCountsItsTransitAndRepeats) {
  // Along the bottom row 0 -> 3, back to 0, then up to 4 and 8: of 8 moves, 3 go
  // back over covered cells.
  const Cells order = {0, 1, 2, 3, 2, 1, 0, 4, 8};
  CoverageTimeline t(12, 12, 0.0, Cells{order[0]});
  for (std::size_t k = 1; k < order.size(); ++k)
    t.AddMove(static_cast<double>(k), 1.0, Cells{order[k]});
  // A turn: no cell swept, no length.
  t.AddMove(9.0, 0.0, Cells{});
  const RunCoverage r = t.Summary();
  EXPECT_EQ(r.productive_path, 5.0);
  EXPECT_EQ(r.transit_path, 3.0);
  // Cells 1, 2, 0 twice; 3, 4, 8 once.
  EXPECT_EQ(r.once, 3);
  EXPECT_EQ(r.twice, 3);
  EXPECT_EQ(r.more, 0);
  EXPECT_DOUBLE_EQ(r.overlap_ratio, 0.5);
  EXPECT_EQ(t.counts()[1], 2u);
  EXPECT_EQ(t.counts()[5], 0u);
  // 6 of 12 cells: 50% of the coverable area at step 8; 90% never; the final C
  // (50%) reached at 8, its half (3 cells) at step 2.
  EXPECT_EQ(r.time_to_coverable[0], 8.0);
  EXPECT_FALSE(r.time_to_coverable[1]);
  EXPECT_EQ(r.time_to_final[0], 2.0);
  EXPECT_EQ(r.time_to_final[3], 8.0);
}

TEST(CoverageTimeline, AMoveSweepingSeveralCellsIsProductiveByItsShareOfNewOnes) {
  // A floor move of 10 mm sweeping 4 pixels, 1 of them new: 2.5 mm productive.
  CoverageTimeline t(8, 8, 0.0, Cells{0, 1, 2});
  t.AddMove(1.0, 10.0, Cells{0, 1, 2, 3});
  const RunCoverage r = t.Summary();
  EXPECT_DOUBLE_EQ(r.productive_path, 2.5);
  EXPECT_DOUBLE_EQ(r.transit_path, 7.5);
  EXPECT_DOUBLE_EQ(r.curve.back().second, 0.5);
}

TEST(CoverageTimeline, MovesShorterThanACellPassTheirLengthOn) {
  // Four moves of 0.25 sweep nothing; the fifth sweeps one new cell: all 1.25 of them
  // productive. A last move over nothing is transit.
  CoverageTimeline t(4, 4, 0.0, Cells{0});
  for (int k = 1; k <= 4; ++k) t.AddMove(k, 0.25, Cells{});
  t.AddMove(5, 0.25, Cells{1});
  t.AddMove(6, 0.5, Cells{});
  const RunCoverage r = t.Summary();
  EXPECT_DOUBLE_EQ(r.productive_path, 1.25);
  EXPECT_DOUBLE_EQ(r.transit_path, 0.5);
  EXPECT_DOUBLE_EQ(r.path_length, 1.75);
}

TEST(CoverageTimeline, ScaledToTheExactCTheMilestonesFollow) {
  // The zigzag's curve scaled to end at 0.6: 50% of the coverable area is then first
  // reached where the unscaled curve reached 0.5 / 0.6 of 12 cells, 10 cells, step 9.
  const Cells order = Zigzag();
  CoverageTimeline t(12, 12, 0.0, Cells{order[0]});
  for (std::size_t k = 1; k < order.size(); ++k)
    t.AddMove(static_cast<double>(k), 1.0, Cells{order[k]});
  const RunCoverage r = ScaledTo(t.Summary(), 0.6);
  EXPECT_DOUBLE_EQ(r.curve.back().second, 0.6);
  EXPECT_EQ(r.time_to_coverable[0], 9.0);
  EXPECT_FALSE(r.time_to_coverable[1]);
  EXPECT_EQ(r.time_to_final[0], 5.0);  // half of the final: 6 cells, as before
}

}  // namespace
}  // namespace topocover
