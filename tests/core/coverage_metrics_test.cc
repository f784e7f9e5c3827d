#include "topocover/core/coverage_metrics.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

TEST(CoverageMetrics, PerfectZigzagOfAnEmptyRoomIsOne) {
  // 100 reachable cells, covered once each with 99 moves.
  const PathMetrics m = ComputePathMetrics(100, 100, 99, GridMinimalPathLength(100));
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_DOUBLE_EQ(*m.l0, 1.0);
  EXPECT_DOUBLE_EQ(*m.l, 1.0);
}

TEST(CoverageMetrics, IncompleteRunIsChargedForWhatItLeftOut) {
  // Half the area covered with a path as long as the minimal one: L0 = 1, L = 2.
  const PathMetrics m = ComputePathMetrics(50, 100, 99, 99);
  EXPECT_DOUBLE_EQ(m.coverage, 0.5);
  EXPECT_DOUBLE_EQ(*m.l0, 1.0);
  EXPECT_DOUBLE_EQ(*m.l, 2.0);
}

TEST(CoverageMetrics, RealArenaUnitsWork) {
  // mm^2 and mm: 7 strips of 100 mm give ||Pm|| = 700; 770 mm driven, 99% covered.
  const PathMetrics m = ComputePathMetrics(0.99e6, 1e6, 770, 700);
  EXPECT_NEAR(*m.l0, 1.1, 1e-12);
  EXPECT_NEAR(*m.l, 1.1 / 0.99, 1e-12);
}

TEST(CoverageMetrics, UndefinedRatiosAreAbsentNotInfinite) {
  const PathMetrics one_cell = ComputePathMetrics(1, 1, 0, GridMinimalPathLength(1));
  EXPECT_FALSE(one_cell.l0.has_value());
  EXPECT_FALSE(one_cell.l.has_value());
  const PathMetrics nothing = ComputePathMetrics(0, 10, 5, 9);
  EXPECT_TRUE(nothing.l0.has_value());
  EXPECT_FALSE(nothing.l.has_value());
  EXPECT_EQ(GridMinimalPathLength(0), 0.0);
}

}  // namespace
}  // namespace topocover
