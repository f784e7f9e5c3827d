// Sensing and stepping on the grid simulator (issue: foundation). Run:
//   build/bench/bench_gridworld --benchmark_counters_tabular=true
#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/sector_stencil.h"
#include "topocover/gridworld/sim_robot.h"

#include <benchmark/benchmark.h>

#include <random>

namespace topocover {
namespace {

// A square world with random discs covering about 10% of it, fixed seed.
GridWorld RandomWorld(int side) {
  WorldMap map;
  map.obstacle = Grid<std::uint8_t>(side, side, 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.0, side);
  const int discs = side * side / 100;
  for (int k = 0; k < discs; ++k) {
    RasterizeCircle({pos(rng), pos(rng), 1.2}, &map.obstacle);
  }
  map.obstacle(side / 2, side / 2) = 0;
  Result<GridWorld> world = GridWorld::Create(std::move(map));
  return std::move(*world);
}

void BM_Sense(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const double range = static_cast<double>(state.range(1));
  const GridWorld world = RandomWorld(side);
  const SectorStencil stencil(range);
  std::vector<CellIndex> cells;
  for (int j = 2; j < side - 2; j += std::max(1, side / 64)) {
    for (int i = 2; i < side - 2; i += std::max(1, side / 64)) {
      if (world.IsStandable({i, j})) cells.push_back({i, j});
    }
  }
  std::vector<RangeReading> readings;
  std::size_t k = 0;
  for (auto _ : state) {
    SenseSectors(world.obstacles(), stencil, cells[k], static_cast<Heading>(k & 3),
                 &readings);
    benchmark::DoNotOptimize(readings.data());
    if (++k == cells.size()) k = 0;
  }
  state.counters["cells"] = static_cast<double>(side) * side;
}
BENCHMARK(BM_Sense)->Args({50, 10})->Args({2000, 10})->Args({50, 3})->Args({2000, 3});

// One sense plus one forward-or-turn step of the simulated robot.
void BM_SenseAndStep(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const GridWorld world = RandomWorld(side);
  SimRobot robot(world, SimRobotOptions{});
  std::vector<RangeReading> readings;
  for (auto _ : state) {
    robot.Sense(&readings);
    if (robot.Forward(1.0).bumped) robot.TurnLeft();
    benchmark::DoNotOptimize(readings.data());
  }
}
BENCHMARK(BM_SenseAndStep)->Arg(50)->Arg(2000);

void BM_CreateWorld(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  for (auto _ : state) {
    GridWorld world = RandomWorld(side);
    benchmark::DoNotOptimize(world.standable().data().data());
  }
  state.SetComplexityN(static_cast<long long>(side) * side);
}
BENCHMARK(BM_CreateWorld)
    ->Arg(50)
    ->Arg(500)
    ->Arg(2000)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace topocover

BENCHMARK_MAIN();
