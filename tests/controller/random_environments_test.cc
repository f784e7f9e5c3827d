// The topological controller over 200 seeded random worlds of lines and circles.
// Regression guards at the levels measured in docs/results.md; the boustrophedon
// oracle, which reads the known grid, is the reference for the path length.
#include "topocover/controller/boustrophedon_oracle.h"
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
  std::vector<double> ls, oracle_ls;
  double MedianL() const { return Median(ls); }
  double OracleMedianL() const { return Median(oracle_ls); }

 private:
  static double Median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : 0.5 * (v[v.size() / 2] + v[(v.size() - 1) / 2]);
  }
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
    SimRobot oracle_robot(*world, ro);
    BoustrophedonOracle oracle(world->obstacles(), world->start().cell,
                               world->start().heading);
    const SimulationResult o = RunSimulation(*world, oracle, oracle_robot);
    if (o.stats.metrics.l) t.oracle_ls.push_back(*o.stats.metrics.l);
  }
  return t;
}

TEST(RandomEnvironments, TheGeneratorIsDeterministic) {
  EXPECT_EQ(RandomEnvironment(17), RandomEnvironment(17));
  EXPECT_FALSE(RandomEnvironment(17) == RandomEnvironment(18));
}

// Measured: every world complete, no bumps, every run finished; median L 1.047 at
// range 10 and 1.048 at range 3, the oracle's 1.056 (docs/results.md). The goal: a
// median of at most 1.05, within 0.01 of the oracle's.
class AtRange : public ::testing::TestWithParam<double> {};

TEST_P(AtRange, EveryWorldIsCoveredWithoutBumps) {
  const Tally t = CoverRandomWorlds(GetParam());
  EXPECT_EQ(t.runs, 200);
  EXPECT_EQ(t.complete, 200);
  EXPECT_EQ(t.bumped, 0);
  EXPECT_EQ(t.unfinished, 0);
  EXPECT_LE(t.MedianL(), 1.05);
  EXPECT_NEAR(t.MedianL(), t.OracleMedianL(), 0.01);
}

INSTANTIATE_TEST_SUITE_P(TenAndThreeCells, AtRange, ::testing::Values(10.0, 3.0));

}  // namespace
}  // namespace topocover
