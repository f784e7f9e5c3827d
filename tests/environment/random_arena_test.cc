// The generated arena family: what every arena of it promises, over 300 seeds.
#include "topocover/environment/random_arena.h"

#include "topocover/environment/environment_format.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <variant>

namespace topocover {
namespace {

double PointSegment(double px, double py, const LineShape& l) {
  const double dx = l.x1 - l.x0, dy = l.y1 - l.y0, len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((px - l.x0) * dx + (py - l.y0) * dy) / len2, 0.0, 1.0) : 0;
  return std::hypot(px - (l.x0 + t * dx), py - (l.y0 + t * dy));
}

TEST(RandomArena, EveryArenaIsAKheperaArenaWithAStartClearOfEverything) {
  std::map<std::string, int> kinds;
  std::map<int, int> regular_sides;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const RandomArena a = MakeRandomArena(seed);
    const Environment& e = a.env;
    ++kinds[a.kind];
    EXPECT_EQ(e.unit, LengthUnit::kMillimetres);
    EXPECT_GE(e.width, 400);
    EXPECT_LE(e.width, 1000);
    EXPECT_GE(e.height, 400);
    EXPECT_LE(e.height, 1000);
    ASSERT_TRUE(e.start.has_value()) << seed;
    const double sx = e.start->x, sy = e.start->y;
    // 27.5 mm of body and 10 mm more, from every wall, disc and the outline.
    EXPECT_GE(std::min({sx, sy, e.width - sx, e.height - sy}), 37.5 - 1e-9) << seed;
    for (const Shape& s : e.shapes) {
      if (const auto* l = std::get_if<LineShape>(&s)) {
        EXPECT_GE(PointSegment(sx, sy, *l), 37.5 - 1e-9) << seed;
        for (double v : {l->x0, l->x1}) EXPECT_TRUE(v >= 0 && v <= e.width) << seed;
        for (double v : {l->y0, l->y1}) EXPECT_TRUE(v >= 0 && v <= e.height) << seed;
      } else {
        const auto& c = std::get<CircleShape>(s);
        EXPECT_GE(std::hypot(sx - c.cx, sy - c.cy) - c.r, 37.5 - 1e-9) << seed;
      }
    }
    if (a.kind == "regular") ++regular_sides[static_cast<int>(e.shapes.size())];
    // The text it is written as reads back as the same arena.
    Result<Environment> back = ParseEnvironment(WriteEnvironment(e), "arena");
    ASSERT_TRUE(back.ok()) << seed << ": " << back.error().ToString();
    EXPECT_EQ(*back, e) << seed;
  }
  for (const char* kind : {"convex", "concave", "regular", "boxes", "passage"})
    EXPECT_GE(kinds[kind], 30) << kind;
  for (int sides = 5; sides <= 8; ++sides) EXPECT_GT(regular_sides[sides], 0) << sides;
}

TEST(RandomArena, TheSameSeedGivesTheSameArenaAndAnotherAnother) {
  EXPECT_EQ(MakeRandomArena(7).env, MakeRandomArena(7).env);
  EXPECT_FALSE(MakeRandomArena(7).env == MakeRandomArena(8).env);
}

TEST(RandomArena, APassageLeavesAGapOfTwoToThreeBodies) {
  int passages = 0;
  for (std::uint64_t seed = 1; seed <= 200 && passages < 20; ++seed) {
    const RandomArena a = MakeRandomArena(seed);
    if (a.kind != "passage") continue;
    ++passages;
    ASSERT_EQ(a.env.shapes.size(), 2u);
    const auto& lower = std::get<LineShape>(a.env.shapes[0]);
    const auto& upper = std::get<LineShape>(a.env.shapes[1]);
    const double gap = std::hypot(upper.x0 - lower.x1, upper.y0 - lower.y1);
    EXPECT_GE(gap, 110 - 1.5) << seed;  // the ends rounded to 0.5 mm
    EXPECT_LE(gap, 165 + 1.5) << seed;
  }
  EXPECT_EQ(passages, 20);
}

}  // namespace
}  // namespace topocover
