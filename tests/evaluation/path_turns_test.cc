// The turns and rotation of floor paths whose answers are known by construction.
#include "topocover/evaluation/path_turns.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace topocover {
namespace {

using Path = std::vector<std::optional<Point2d>>;
constexpr double kPi = std::numbers::pi;

// Points every `step_mm` along the segment from a to b, b included, a not.
void AddLeg(Path* path, Point2d a, Point2d b, double step_mm = 5.0) {
  const double d = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(std::ceil(d / step_mm)));
  for (int k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    path->push_back(Point2d{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
}

// A boustrophedon of `strips` strips of `length_mm`, `dx_mm` apart.
Path Zigzag(int strips, double length_mm, double dx_mm) {
  Path path{Point2d{0, 0}};
  Point2d at{0, 0};
  for (int s = 0; s < strips; ++s) {
    const Point2d end{s % 2 == 0 ? length_mm : 0.0, at.y};
    AddLeg(&path, at, end);
    at = end;
    if (s + 1 < strips) {
      const Point2d up{at.x, at.y + dx_mm};
      AddLeg(&path, at, up);
      at = up;
    }
  }
  return path;
}

TEST(CountTurns, AStraightRunWithTrackerNoiseHasNone) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.4);
  Path path;
  for (int k = 0; k <= 400; ++k)
    path.push_back(Point2d{2.0 * k + noise(rng), noise(rng)});
  const PathTurns t = CountTurns(path);
  EXPECT_EQ(t.turns, 0);
  EXPECT_LT(t.rotation_rad, 0.02);
  EXPECT_EQ(t.strips, 1);
}

TEST(CountTurns, AZigzagTurnsTwiceAtEveryStripEnd) {
  // n strips: n - 1 U-turns of two right angles each, 55 mm apart.
  for (int strips : {2, 5, 8}) {
    const PathTurns t = CountTurns(Zigzag(strips, 400, 55));
    EXPECT_EQ(t.turns, 2 * (strips - 1)) << strips;
    EXPECT_NEAR(t.rotation_rad, (strips - 1) * kPi, 1e-9) << strips;
    EXPECT_EQ(t.strips, strips);  // the 55 mm steps between them are not strips
  }
}

TEST(CountTurns, ACornerRoundedInShortSegmentsIsOneTurn) {
  // A right angle driven round an arc of 10 mm radius in 9 steps of 10 degrees.
  Path path{Point2d{0, 0}};
  AddLeg(&path, {0, 0}, {200, 0});
  for (int k = 1; k <= 9; ++k) {
    const double a = -kPi / 2 + k * kPi / 18;
    path.push_back(Point2d{200 + 10 * std::cos(a), 10 + 10 * std::sin(a)});
  }
  AddLeg(&path, {210, 10}, {210, 210});
  const PathTurns t = CountTurns(path);
  EXPECT_EQ(t.turns, 1);
  EXPECT_NEAR(t.rotation_rad, kPi / 2, 0.05);
}

TEST(CountTurns, ATurnOnTheSpotIsOneTurn) {
  // Seen from above, the centre stops while the robot turns: repeated positions.
  Path path{Point2d{0, 0}};
  AddLeg(&path, {0, 0}, {200, 0});
  for (int k = 0; k < 10; ++k) path.push_back(Point2d{200, 0});
  AddLeg(&path, {200, 0}, {200, -150});
  const PathTurns t = CountTurns(path);
  EXPECT_EQ(t.turns, 1);
  EXPECT_NEAR(t.rotation_rad, kPi / 2, 1e-9);
}

TEST(CountTurns, ASmoothArcRotatesWithoutTurning) {
  // Once round a circle of 200 mm: a rotation of 2 pi (less the share of the first
  // and last simplified segments), no turn.
  Path path;
  for (int k = 0; k <= 720; ++k) {
    const double a = 2 * kPi * k / 720;
    path.push_back(Point2d{200 * std::cos(a), 200 * std::sin(a)});
  }
  const PathTurns t = CountTurns(path);
  EXPECT_EQ(t.turns, 0);
  EXPECT_EQ(t.strips, 0);
  EXPECT_GT(t.rotation_rad, 2 * kPi - 0.4);
  EXPECT_LE(t.rotation_rad, 2 * kPi);
}

TEST(CountTurns, NoTurnIsCountedAcrossALoss) {
  Path path{Point2d{0, 0}};
  AddLeg(&path, {0, 0}, {200, 0});
  path.push_back(std::nullopt);
  path.push_back(Point2d{200, 0});
  AddLeg(&path, {200, 0}, {200, 200});
  const PathTurns t = CountTurns(path);
  EXPECT_EQ(t.turns, 0);
  EXPECT_EQ(t.rotation_rad, 0);
}

TEST(CountTurns, AGridPathInCells) {
  // A boustrophedon of 4 columns 6 cells tall on the grid, a cell a step: 4 strips, 6
  // right-angled turns, no simplification needed.
  Path path;
  for (int col = 0; col < 4; ++col) {
    for (int k = 0; k < 6; ++k)
      path.push_back(Point2d{static_cast<double>(col), col % 2 ? 5.0 - k : k * 1.0});
  }
  const PathTurns t = CountTurns(path, {1e-6, 0.0, 30.0, 3.0});
  EXPECT_EQ(t.strips, 4);
  EXPECT_EQ(t.turns, 6);
  EXPECT_NEAR(t.rotation_rad, 3 * kPi, 1e-9);
}

TEST(PathTurnsOptions, RefusesWhatCannotBeRight) {
  std::string why;
  EXPECT_TRUE(PathTurnsOptions{}.IsValid(&why));
  EXPECT_FALSE((PathTurnsOptions{-1, 30, 30, 165}.IsValid(&why)));
  EXPECT_FALSE((PathTurnsOptions{2, 30, 0, 165}.IsValid(&why)));
  EXPECT_FALSE((PathTurnsOptions{2, NAN, 30, 165}.IsValid(&why)));
  EXPECT_FALSE((PathTurnsOptions{2, 30, 30, 0}.IsValid(&why)));
  EXPECT_FALSE((PathTurnsOptions{0, 30, 30, 165}.IsValid(&why)));
}

}  // namespace
}  // namespace topocover
