#include "topocover/core/coverage_metrics.h"

#include "topocover/core/coverage_goal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

namespace topocover {
namespace {

TEST(CoverageGoal, IsMetAtItsBoundsAndNotPastThem) {
  const CoverageGoal goal;  // C >= 0.95 and L <= 1.2
  EXPECT_TRUE(goal.MetBy(0.95, 1.2));
  EXPECT_TRUE(goal.MetBy(1.0, 1.0));
  EXPECT_FALSE(goal.MetBy(0.9499, 1.0));
  EXPECT_FALSE(goal.MetBy(0.99, 1.2001));
  EXPECT_FALSE(goal.MetBy(0.99, std::nullopt));  // nothing covered: no L
  EXPECT_EQ(goal.Describe(), "C >= 0.95 and L <= 1.2");
  EXPECT_EQ((CoverageGoal{0.98, 1.05}).Describe(), "C >= 0.98 and L <= 1.05");
}

TEST(CoverageGoal, RefusesBoundsNoRunCouldMeanWithANamedReason) {
  std::string why;
  EXPECT_TRUE(CoverageGoal{}.IsValid(&why));
  EXPECT_FALSE((CoverageGoal{1.5, 1.2}).IsValid(&why));
  EXPECT_NE(why.find("C"), std::string::npos);
  EXPECT_FALSE((CoverageGoal{0.95, 0.0}).IsValid(&why));
  EXPECT_NE(why.find("L"), std::string::npos);
  EXPECT_FALSE((CoverageGoal{0.95, std::nan("")}).IsValid(&why));
  EXPECT_FALSE((CoverageGoal{std::nan(""), 1.2}).IsValid(&why));
}

}  // namespace
}  // namespace topocover
