// Full coverage runs of the topological controller on the grid simulator (issue:
// the topological controller). Run:
//   build/bench/bench_controller
// BM_FullRun/default: the embedded 50 x 50 environment. BM_FullRunRandom/N: seeded
// random worlds of N x N cells with obstacles in proportion to the area, for the
// growth with the number of cells. BM_FullRunFloorPlan: lab_ipa.png resampled to
// 1000 cells across (0.0432 m per cell).
#include "topocover/controller/random_bounce.h"
#include "topocover/controller/topological_coverage.h"
#include "topocover/environment/default_environment.h"
#include "topocover/environment/environment_format.h"
#include "topocover/environment/random_environment.h"
#include "topocover/gridworld/occupancy_image.h"
#include "topocover/gridworld/simulation.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace topocover {
namespace {

void RunOnce(benchmark::State& state, const GridWorld& world) {
  long long steps = 0, cells = 0, covered = 0;
  for (auto _ : state) {
    SimRobot robot(world);
    TopologicalCoverage controller;
    SimulationOptions o;
    o.record_trace = false;
    const SimulationResult r = RunSimulation(world, controller, robot, o);
    steps = r.stats.steps;
    cells = r.stats.cells_reachable;
    covered = r.stats.covered;
    if (!r.finished) state.SkipWithError(("run did not finish: " + r.failure).c_str());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["C"] =
      cells ? static_cast<double>(covered) / static_cast<double>(cells) : 0.0;
  state.SetComplexityN(cells);
}

void BM_FullRunDefault(benchmark::State& state) {
  Result<Environment> env =
      ParseEnvironment(DefaultEnvironmentText(), "embedded:default");
  Result<GridWorld> world = GridWorld::Create(*Rasterize(*env));
  RunOnce(state, *world);
}
BENCHMARK(BM_FullRunDefault)->Unit(benchmark::kMillisecond);

// The coverage timeline's share of that run (RunSimulation builds it as the robot
// moves): the same run's cells fed to a CoverageTimeline alone, one a move.
void BM_CoverageTimelineDefault(benchmark::State& state) {
  Result<Environment> env =
      ParseEnvironment(DefaultEnvironmentText(), "embedded:default");
  Result<GridWorld> world = GridWorld::Create(*Rasterize(*env));
  SimRobot robot(*world);
  TopologicalCoverage controller;
  const SimulationResult run = RunSimulation(*world, controller, robot);
  const std::size_t w = static_cast<std::size_t>(world->width());
  std::vector<std::size_t> cells;
  for (const CellIndex& c : run.path)
    cells.push_back(static_cast<std::size_t>(c.j) * w + static_cast<std::size_t>(c.i));
  for (auto _ : state) {
    CoverageTimeline t(w * static_cast<std::size_t>(world->height()),
                       run.stats.cells_reachable, 0.0,
                       std::span<const std::size_t>(cells.data(), 1));
    for (std::size_t k = 1; k < cells.size(); ++k)
      t.AddMove(static_cast<double>(k), 1.0, std::span<const std::size_t>(&cells[k], 1));
    benchmark::DoNotOptimize(t.Summary());
  }
  state.counters["moves"] = static_cast<double>(cells.size() - 1);
}
BENCHMARK(BM_CoverageTimelineDefault)->Unit(benchmark::kMicrosecond);

// The baseline in the same process: the bare simulator, driven by random bounce for
// the topological controller's number of steps on the same world (sensing every
// step too), so the ratio BM_FullRunDefault / BM_SimulatorOnlyDefault is the
// controller's own cost, free of the machine's speed.
void BM_SimulatorOnlyDefault(benchmark::State& state) {
  Result<Environment> env =
      ParseEnvironment(DefaultEnvironmentText(), "embedded:default");
  Result<GridWorld> world = GridWorld::Create(*Rasterize(*env));
  long long steps = 0;
  {
    SimRobot robot(*world);
    TopologicalCoverage controller;
    steps = RunSimulation(*world, controller, robot).stats.steps;
  }
  // Random bounce that also senses before every command, as the controller does.
  class SensingBounce final : public CoveragePlanner {
   public:
    std::string_view Name() const override { return "sensing-bounce"; }
    PlannerStatus Step(Robot& robot) override {
      robot.Sense(&readings_);
      benchmark::DoNotOptimize(readings_.data());
      return bounce_.Step(robot);
    }
    bool EndsByItself() const override { return false; }

   private:
    RandomBounce bounce_;
    std::vector<RangeReading> readings_;
  };
  for (auto _ : state) {
    SimRobot robot(*world);
    SensingBounce bounce;
    SimulationOptions o;
    o.max_steps = steps;
    o.record_trace = false;
    const SimulationResult r = RunSimulation(*world, bounce, robot, o);
    benchmark::DoNotOptimize(r.stats.steps);
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_SimulatorOnlyDefault)->Unit(benchmark::kMillisecond);

void BM_FullRunRandom(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const RandomEnvironmentOptions o = RandomEnvironmentOptions::Scaled(side);
  Result<GridWorld> world = GridWorld::Create(*Rasterize(RandomEnvironment(7, o)));
  RunOnce(state, *world);
}
BENCHMARK(BM_FullRunRandom)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN)
    ->Iterations(1);

void BM_FullRunFloorPlan(benchmark::State& state) {
  OccupancyImageOptions o;
  o.cell_size_m = 0.0432;
  Result<WorldMap> map = LoadOccupancyImage(
      (std::filesystem::path(TOPOCOVER_DATASETS_DIR) / "floorplans/lab_ipa.png").string(),
      o);
  if (!map) {
    state.SkipWithError(map.error().ToString().c_str());
    return;
  }
  Result<GridWorld> world = GridWorld::Create(std::move(*map));
  RunOnce(state, *world);
}
BENCHMARK(BM_FullRunFloorPlan)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace topocover

BENCHMARK_MAIN();
