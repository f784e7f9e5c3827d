#include "topocover/controller/free_space_belief.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <numbers>

namespace topocover {
namespace {

// Eight 45-degree sectors of range R, as the grid simulator has.
RobotDescription EightSectors(double range) {
  RobotDescription d;
  for (int k = 0; k < 8; ++k) {
    double b = k * std::numbers::pi / 4;
    if (b > std::numbers::pi) b -= 2 * std::numbers::pi;
    d.sensors.push_back({b, std::numbers::pi / 8, range});
  }
  return d;
}

std::vector<RangeReading> Readings(std::initializer_list<std::optional<double>> d) {
  std::vector<RangeReading> r;
  for (const auto& v : d) r.push_back({v});
  return r;
}

TEST(FreeSpaceBelief, TheSearchFromTheRobotsCellSetsOutWhateverThatCellIsHeldToBe) {
  // The robot stands in (0, 0); a bump or a reading has since marked it as an
  // obstacle (something in a corner its body leaves). The safe cells beside it are
  // still reached from it, nearest first.
  FreeSpaceBeliefOptions o;
  o.clearance_cells = 0;
  FreeSpaceBelief b(EightSectors(5), o);
  for (int i = -2; i <= 2; ++i) b.SetState({i, 0}, CellState::kFree);
  b.SetState({0, 0}, CellState::kObstacle);
  std::vector<CellIndex> seen;
  b.VisitSafeCellsFrom({0, 0}, [&](CellIndex c) {
    seen.push_back(c);
    return true;
  });
  ASSERT_EQ(seen.size(), 5u);
  EXPECT_EQ(seen[0], (CellIndex{0, 0}));
  for (std::size_t k = 1; k < 3; ++k) EXPECT_EQ(std::abs(seen[k].i), 1);
  for (std::size_t k = 3; k < 5; ++k) EXPECT_EQ(std::abs(seen[k].i), 2);
}

TEST(FreeSpaceBelief, NothingSeenMeansFreeUpToRange) {
  FreeSpaceBelief b(EightSectors(5), {});
  b.Integrate({{0, 0}, 0}, Readings({{}, {}, {}, {}, {}, {}, {}, {}}));
  EXPECT_TRUE(b.IsFree({5, 0}));
  EXPECT_TRUE(b.IsFree({-3, -3}));
  EXPECT_EQ(b.State({6, 0}), CellState::kUnknown);  // beyond range
  EXPECT_EQ(b.State({0, 0}), CellState::kUnknown);  // its own cell is not sensed
  EXPECT_TRUE(b.IsSafe({2, 0}));
  EXPECT_FALSE(b.IsSafe({1, 0}));  // needs the robot's own cell: AssumeSafe
  b.AssumeSafe({0, 0});
  EXPECT_TRUE(b.IsSafe({1, 0}));
}

TEST(FreeSpaceBelief, AUniqueNearestCellIsTheObstacle) {
  FreeSpaceBelief b(EightSectors(10), {});
  // Sensor 0 (ahead) sees something at distance 2: only (2, 0) is at 2 in its field.
  b.Integrate({{0, 0}, 0}, Readings({2.0, {}, {}, {}, {}, {}, {}, {}}));
  EXPECT_EQ(b.State({2, 0}), CellState::kObstacle);
  EXPECT_TRUE(b.IsFree({1, 0}));
  EXPECT_EQ(b.State({3, 0}), CellState::kUnknown);  // hidden behind it
  EXPECT_FALSE(b.IsSafe({1, 0}));
}

TEST(FreeSpaceBelief, ReadingsRotateWithTheRobot) {
  FreeSpaceBelief b(EightSectors(10), {});
  // Facing +v (dir 1), "ahead" is +v.
  b.Integrate({{5, 5}, 1}, Readings({3.0, {}, {}, {}, {}, {}, {}, {}}));
  EXPECT_EQ(b.State({5, 8}), CellState::kObstacle);
  EXPECT_TRUE(b.IsFree({5, 7}));
}

TEST(FreeSpaceBelief, ATieWaitsUntilAllButOneCandidateIsSeenFree) {
  FreeSpaceBelief b(EightSectors(10), {});
  // Sensor 1 (45 degrees left) at sqrt(5): (2, 1) or (1, 2).
  b.Integrate({{0, 0}, 0}, Readings({{}, std::sqrt(5.0), {}, {}, {}, {}, {}, {}}));
  EXPECT_EQ(b.State({2, 1}), CellState::kUnknown);
  EXPECT_EQ(b.State({1, 2}), CellState::kUnknown);
  EXPECT_EQ(b.pending_constraints(), 1u);
  // Later, (1, 2) is seen free from elsewhere: the obstacle must be (2, 1).
  b.SetState({1, 2}, CellState::kFree);
  EXPECT_EQ(b.State({2, 1}), CellState::kObstacle);
  EXPECT_EQ(b.pending_constraints(), 0u);
}

TEST(FreeSpaceBelief, ACandidateSeenAsAnObstacleExplainsTheTie) {
  FreeSpaceBelief b(EightSectors(10), {});
  b.Integrate({{0, 0}, 0}, Readings({{}, std::sqrt(5.0), {}, {}, {}, {}, {}, {}}));
  b.SetState({1, 2}, CellState::kObstacle);
  // Nothing is learnt of (2, 1): the reading is explained by (1, 2).
  EXPECT_EQ(b.State({2, 1}), CellState::kUnknown);
  EXPECT_EQ(b.pending_constraints(), 0u);
}

TEST(FreeSpaceBelief, GrowsInEveryDirectionAndKeepsWhatItKnew) {
  FreeSpaceBelief b(EightSectors(2), {});
  b.AssumeSafe({0, 0});
  b.AddVisit({0, 0});
  b.SetState({-500, 300}, CellState::kObstacle);
  b.SetState({700, -900}, CellState::kFree);
  b.AddVisit({700, -900});
  EXPECT_TRUE(b.IsSafe({0, 0}));
  EXPECT_EQ(b.Visits({0, 0}), 1u);
  EXPECT_EQ(b.State({-500, 300}), CellState::kObstacle);
  EXPECT_EQ(b.Visits({700, -900}), 1u);
  EXPECT_EQ(b.State({100000, 0}), CellState::kUnknown);
}

TEST(FreeSpaceBelief, ClearanceIsAnOption) {
  FreeSpaceBeliefOptions o;
  o.clearance_cells = 2;
  FreeSpaceBelief b(EightSectors(10), o);
  b.AssumeSafe({0, 0});
  EXPECT_TRUE(b.IsFree({2, 2}));
  EXPECT_TRUE(b.IsSafe({0, 0}));
  EXPECT_FALSE(b.IsSafe({1, 0}));
  std::string why;
  o.clearance_cells = -1;
  EXPECT_FALSE(o.IsValid(&why));
}

std::vector<RangeReading> NothingSeen() {
  return Readings({{}, {}, {}, {}, {}, {}, {}, {}});
}

// (2, 0) named the obstacle by the forward sensor from (0, 0).
FreeSpaceBelief NamedAhead(int free_views_to_clear) {
  FreeSpaceBeliefOptions o;
  o.free_views_to_clear = free_views_to_clear;
  FreeSpaceBelief b(EightSectors(3), o);
  b.Integrate({{0, 0}, 0}, Readings({2.0, {}, {}, {}, {}, {}, {}, {}}));
  return b;
}

TEST(FreeSpaceBelief, ByDefaultObstacleEvidenceWinsOverFree) {
  FreeSpaceBelief b = NamedAhead(0);
  for (int k = 0; k < 5; ++k) b.Integrate({{1, 0}, 0}, NothingSeen());
  EXPECT_EQ(b.State({2, 0}), CellState::kObstacle);
}

TEST(FreeSpaceBelief, AnObstacleSeenFreeByMoreReadingsThanNamedItIsCleared) {
  FreeSpaceBelief b = NamedAhead(1);
  ASSERT_EQ(b.State({2, 0}), CellState::kObstacle);
  // From (1, 0) only the forward sensor's field holds (2, 0): one free reading
  // against the one that named it.
  b.Integrate({{1, 0}, 0}, NothingSeen());
  EXPECT_EQ(b.State({2, 0}), CellState::kObstacle);
  // From (1, 1) the 45-degree right sensor sees it free too: one more than named it.
  b.Integrate({{1, 1}, 0}, NothingSeen());
  EXPECT_EQ(b.State({2, 0}), CellState::kFree);
  EXPECT_EQ(b.cleared_obstacles(), 1u);
}

TEST(FreeSpaceBelief, EachReadingThatNamesAnObstacleAgainNeedsOneMoreFreeView) {
  FreeSpaceBelief b = NamedAhead(1);
  b.Integrate({{0, 0}, 0}, Readings({2.0, {}, {}, {}, {}, {}, {}, {}}));  // again
  for (int k = 0; k < 2; ++k) b.Integrate({{1, 0}, 0}, NothingSeen());
  EXPECT_EQ(b.State({2, 0}), CellState::kObstacle);
  b.Integrate({{1, 0}, 0}, NothingSeen());
  EXPECT_EQ(b.State({2, 0}), CellState::kFree);
}

TEST(FreeSpaceBelief, AReadingBeyondTheRangeNamesACellOneFreeViewClears) {
  FreeSpaceBeliefOptions o;
  o.free_views_to_clear = 1;
  o.range_tolerance = 0.5;
  FreeSpaceBelief b(EightSectors(3), o);
  // 3.4 is past the forward sensor's range of 3 (a robot may report it): the field's
  // last cell ahead, (3, 0), is the one within the tolerance.
  b.Integrate({{0, 0}, 0}, Readings({3.4, {}, {}, {}, {}, {}, {}, {}}));
  ASSERT_EQ(b.State({3, 0}), CellState::kObstacle);
  b.Integrate({{2, 0}, 0}, NothingSeen());
  EXPECT_EQ(b.State({3, 0}), CellState::kFree);
}

TEST(FreeSpaceBelief, AClearedCellNamedAgainIsAnObstacleForGood) {
  FreeSpaceBelief b = NamedAhead(1);
  b.Integrate({{1, 0}, 0}, NothingSeen());
  b.Integrate({{1, 1}, 0}, NothingSeen());
  ASSERT_EQ(b.State({2, 0}), CellState::kFree);
  // Named again (from (0, 0) it is the only cell at distance 2 ahead): an obstacle,
  // and no number of free views clears it a second time.
  b.Integrate({{0, 0}, 0}, Readings({2.0, {}, {}, {}, {}, {}, {}, {}}));
  EXPECT_EQ(b.State({2, 0}), CellState::kObstacle);
  for (int k = 0; k < 5; ++k) b.Integrate({{1, 0}, 0}, NothingSeen());
  EXPECT_EQ(b.State({2, 0}), CellState::kObstacle);
}

TEST(FreeSpaceBelief, AnObstacleIsClearableUntilSetDirectlyOrClearedOnce) {
  // Named by a reading, with free views counted: clearable. Exact sensors (no free
  // views counted), a contact, or a cell cleared and named again: not.
  EXPECT_TRUE(NamedAhead(1).Clearable({2, 0}));
  EXPECT_FALSE(NamedAhead(1).Clearable({1, 0}));  // free, not an obstacle
  EXPECT_FALSE(NamedAhead(0).Clearable({2, 0}));
  FreeSpaceBelief contact = NamedAhead(1);
  contact.SetState({2, 0}, CellState::kObstacle);
  EXPECT_FALSE(contact.Clearable({2, 0}));
  FreeSpaceBelief again = NamedAhead(1);
  again.Integrate({{1, 0}, 0}, NothingSeen());
  again.Integrate({{1, 1}, 0}, NothingSeen());
  again.Integrate({{0, 0}, 0}, Readings({2.0, {}, {}, {}, {}, {}, {}, {}}));
  ASSERT_EQ(again.State({2, 0}), CellState::kObstacle);
  EXPECT_FALSE(again.Clearable({2, 0}));
}

TEST(FreeSpaceBelief, AnObstacleSetDirectlyIsNeverCleared) {
  FreeSpaceBeliefOptions o;
  o.free_views_to_clear = 1;
  FreeSpaceBelief b(EightSectors(3), o);
  b.SetState({2, 0}, CellState::kObstacle);  // a contact
  for (int k = 0; k < 5; ++k) b.Integrate({{1, 0}, 0}, NothingSeen());
  EXPECT_EQ(b.State({2, 0}), CellState::kObstacle);
  std::string why;
  o.free_views_to_clear = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("free views"), std::string::npos);
}

}  // namespace
}  // namespace topocover
