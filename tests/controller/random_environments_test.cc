// The topological controller over 200 seeded random worlds of lines and circles.
// Regression guards at the levels measured in docs/results.md.
#include "topocover/controller/topological_coverage.h"
#include "topocover/environment/random_environment.h"
#include "topocover/gridworld/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace topocover {
namespace {

struct Tally {
  int runs = 0, complete = 0, bumped = 0, unfinished = 0;
  double worst_c = 1.0;
  std::vector<double> ls;
};

Tally CoverRandomWorlds(double range) {
  Tally t;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Result<WorldMap> map = Rasterize(RandomEnvironment(seed));
    Result<GridWorld> world = GridWorld::Create(std::move(*map));
    if (!world) continue;
    SimRobotOptions ro;
    ro.sensor_range_cells = range;
    SimRobot robot(*world, ro);
    TopologicalCoverage controller;
    const SimulationResult r = RunSimulation(*world, controller, robot);
    ++t.runs;
    t.complete += r.stats.never == 0;
    t.bumped += r.stats.bumps > 0;
    t.unfinished += !r.finished;
    // A failed run says why.
    if (r.failed) {
      EXPECT_FALSE(r.failure.empty()) << "seed " << seed;
    }
    if (r.stats.metrics.l) t.ls.push_back(*r.stats.metrics.l);
  }
  std::sort(t.ls.begin(), t.ls.end());
  return t;
}

TEST(RandomEnvironments, TheGeneratorIsDeterministic) {
  EXPECT_EQ(RandomEnvironment(17), RandomEnvironment(17));
  EXPECT_FALSE(RandomEnvironment(17) == RandomEnvironment(18));
}

// Measured: every world complete, no bumps, every run finished, median L 1.074 at
// range 10 and 1.054 at range 3 (docs/results.md).
class AtRange : public ::testing::TestWithParam<double> {};

TEST_P(AtRange, EveryWorldIsCoveredWithoutBumps) {
  const Tally t = CoverRandomWorlds(GetParam());
  EXPECT_EQ(t.runs, 200);
  EXPECT_EQ(t.complete, 200);
  EXPECT_EQ(t.bumped, 0);
  EXPECT_EQ(t.unfinished, 0);
  EXPECT_LE(t.ls[t.ls.size() / 2], 1.10);
}

INSTANTIATE_TEST_SUITE_P(TenAndThreeCells, AtRange, ::testing::Values(10.0, 3.0));

}  // namespace
}  // namespace topocover
