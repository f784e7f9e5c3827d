#include "topocover/controller/random_bounce.h"

#include "topocover/environment/default_environment.h"
#include "topocover/environment/environment_format.h"
#include "topocover/gridworld/simulation.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

GridWorld DefaultWorld() {
  Result<Environment> env =
      ParseEnvironment(DefaultEnvironmentText(), "embedded:default");
  Result<WorldMap> map = Rasterize(*env);
  Result<GridWorld> w = GridWorld::Create(std::move(*map));
  EXPECT_TRUE(w.ok());
  return std::move(*w);
}

SimulationResult Bounce(const GridWorld& world, std::uint64_t seed, long long steps) {
  SimRobot robot(world);
  RandomBounce planner(RandomBounceOptions{seed});
  SimulationOptions o;
  o.max_steps = steps;
  return RunSimulation(world, planner, robot, o);
}

TEST(RandomBounce, TheSameSeedGivesTheSameRun) {
  const GridWorld world = DefaultWorld();
  const SimulationResult a = Bounce(world, 7, 3000);
  const SimulationResult b = Bounce(world, 7, 3000);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.stats.covered, b.stats.covered);
  EXPECT_EQ(a.stats.bumps, b.stats.bumps);
}

TEST(RandomBounce, DifferentSeedsGiveDifferentRuns) {
  const GridWorld world = DefaultWorld();
  EXPECT_NE(Bounce(world, 1, 3000).path, Bounce(world, 2, 3000).path);
}

TEST(RandomBounce, EndsAtItsBudgetWithoutFailingAndCoversSomething) {
  const GridWorld world = DefaultWorld();
  const SimulationResult r = Bounce(world, 3, 2000);
  EXPECT_FALSE(r.finished);
  EXPECT_FALSE(r.failed);
  EXPECT_EQ(r.stats.steps, 2000);
  EXPECT_GT(r.stats.covered, 50);
  EXPECT_GT(r.stats.bumps, 0);
  // Turns come only after bumps: at most two per bump.
  EXPECT_LE(r.stats.turns, 2 * r.stats.bumps);
  // The trace has one entry per step plus the start.
  EXPECT_EQ(r.trace.size(), 2001u);
  EXPECT_EQ(static_cast<long long>(r.path.size()), r.stats.metrics.path_length + 1);
}

}  // namespace
}  // namespace topocover
