#include "topocover/floorsim/fan_caster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace topocover::floorsim {
namespace {

// A world of `walls` random segments and a few discs, in a 2 x 2 m square.
FloorWorld RandomWorld(int walls, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> at(-1000, 1000), len(-300, 300);
  FloorWorld w;
  for (int k = 0; k < walls; ++k) {
    const Point2d a{at(rng), at(rng)};
    w.walls.push_back({a, {a.x + len(rng), a.y + len(rng)}});
  }
  for (int k = 0; k < 5; ++k)
    w.discs.push_back({{at(rng), at(rng)}, 20 + 0.1 * std::abs(len(rng))});
  return w;
}

TEST(FanCaster, AgreesWithOneRayAtATimeOnRandomWorlds) {
  // The truth: each ray cast on its own against every surface (CastRay).
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const FloorWorld w = RandomWorld(100, seed);
    const int n = 360;
    const double step = 2 * std::numbers::pi / n;
    const FanCaster fan(step, n);
    std::mt19937_64 rng(seed + 100);
    std::uniform_real_distribution<double> at(-900, 900), turn(-4, 4);
    for (int trial = 0; trial < 10; ++trial) {
      const Point2d o{at(rng), at(rng)};
      const double first = turn(rng);
      std::vector<double> d;
      fan.Cast(w, o, first, 1500, &d);
      ASSERT_EQ(d.size(), static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        const std::optional<RayHit> hit = CastRay(w, o, first + k * step, 1500);
        if (!hit) {
          EXPECT_FALSE(std::isfinite(d[k])) << "seed " << seed << " ray " << k;
        } else {
          EXPECT_NEAR(d[k], hit->distance, 1e-6) << "seed " << seed << " ray " << k;
        }
      }
    }
  }
}

TEST(FanCaster, APartialFanSeesOnlyWithinItsArc) {
  // A wall square across +x at 1000 mm and one across -x: a 90 degree fan facing +x
  // sees the first only, d = 1000 / cos(angle).
  FloorWorld w;
  w.walls.push_back({{1000, -5000}, {1000, 5000}});
  w.walls.push_back({{-1000, -5000}, {-1000, 5000}});
  const FanCaster fan(std::numbers::pi / 180, 91);
  std::vector<double> d;
  fan.Cast(w, {0, 0}, -std::numbers::pi / 4, 8000, &d);
  for (int k = 0; k <= 90; ++k)
    EXPECT_NEAR(d[k], 1000 / std::cos((k - 45) * std::numbers::pi / 180), 1e-9) << k;
}

TEST(FanCaster, AWallThroughTheOriginStopsEveryRayAtOnceAsOneRayFindsIt) {
  // A ring transducer pressed against a wall stands on it.
  FloorWorld w;
  w.walls.push_back({{-100, 0}, {100, 0}});
  w.walls.push_back({{-100, 500}, {100, 500}});
  const FanCaster fan(std::numbers::pi / 8, 16);
  std::vector<double> d;
  std::vector<int> surface;
  fan.Cast(w, {0, 0}, 0.1, 1000, &d, &surface);
  for (int k = 0; k < 16; ++k) {
    const std::optional<RayHit> hit =
        CastRay(w, {0, 0}, 0.1 + k * std::numbers::pi / 8, 1000);
    ASSERT_TRUE(hit.has_value()) << k;
    EXPECT_DOUBLE_EQ(d[k], hit->distance) << k;
    EXPECT_EQ(surface[k], 0) << k;
  }
}

TEST(FanCaster, SurfacesBeyondRangeAreNotSeen) {
  FloorWorld w;
  w.walls.push_back({{1000, -10}, {1000, 10}});
  w.discs.push_back({{0, 700}, 50});
  const FanCaster fan(std::numbers::pi / 2, 4);  // +x, +y, -x, -y
  std::vector<double> d;
  fan.Cast(w, {0, 0}, 0, 900, &d);
  EXPECT_FALSE(std::isfinite(d[0]));  // the wall at 1000
  EXPECT_NEAR(d[1], 650, 1e-9);       // the disc's near side
  EXPECT_FALSE(std::isfinite(d[2]));
}

}  // namespace
}  // namespace topocover::floorsim
