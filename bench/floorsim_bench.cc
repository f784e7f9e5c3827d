// Range sensing on the continuous floor (issue: landmark detection by sensor type).
// Run:
//   build/bench/bench_floorsim
// BM_LaserSense: a 360-beam scan (1 degree apart, 8 m, noise and quantisation on)
// from 32 poses in a 2 x 2 m room of 100 random walls and 5 posts, the fan caster
// meeting each surface only with the beams it subtends; BM_LaserSenseOneRayAtATime:
// the same scan cast beam by beam against every surface (the baseline, same run).
// BM_SonarSense, BM_InfraredSense: a 16-transducer ring and the Khepera's eight
// sensors in the same room. A whole coverage run of
// the topological controller is timed by `topocover sim --arena` itself.
#include "topocover/floorsim/fan_caster.h"
#include "topocover/floorsim/infrared_model.h"
#include "topocover/floorsim/laser_model.h"
#include "topocover/floorsim/sonar_model.h"

#include <benchmark/benchmark.h>

#include <numbers>
#include <random>

namespace topocover::floorsim {
namespace {

FloorWorld RandomRoom(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> at(-1000, 1000), len(-300, 300);
  FloorWorld w;
  w.walls = {{{-1000, -1000}, {1000, -1000}},
             {{1000, -1000}, {1000, 1000}},
             {{1000, 1000}, {-1000, 1000}},
             {{-1000, 1000}, {-1000, -1000}}};
  while (w.walls.size() < 100) {
    const Point2d a{at(rng), at(rng)};
    w.walls.push_back({a, {a.x + len(rng), a.y + len(rng)}});
  }
  for (int k = 0; k < 5; ++k) w.discs.push_back({{at(rng), at(rng)}, 30});
  return w;
}

std::vector<Pose2d> Poses() {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> at(-900, 900), turn(-3.14, 3.14);
  std::vector<Pose2d> p;
  for (int k = 0; k < 32; ++k) p.push_back({at(rng), at(rng), turn(rng)});
  return p;
}

LaserOptions FullCircle() {
  LaserOptions o;
  o.fov_deg = 360;
  o.resolution_deg = 1;
  return o;
}

void BM_LaserScanNoiseless(benchmark::State& state) {
  const FloorWorld world = RandomRoom(1);
  const std::vector<Pose2d> poses = Poses();
  const LaserModel laser(FullCircle());
  std::vector<double> d;
  std::size_t k = 0;
  for (auto _ : state) {
    laser.Scan(world, poses[k++ % poses.size()], &d);
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_LaserScanNoiseless);

void BM_LaserSenseOneRayAtATime(benchmark::State& state) {
  const FloorWorld world = RandomRoom(1);
  const std::vector<Pose2d> poses = Poses();
  std::vector<double> d(360);
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose2d& p = poses[k++ % poses.size()];
    for (int b = 0; b < 360; ++b) {
      const std::optional<RayHit> hit =
          CastRay(world, {p.x, p.y}, p.theta + b * std::numbers::pi / 180, 8000);
      d[static_cast<std::size_t>(b)] = hit ? hit->distance : 0;
    }
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_LaserSenseOneRayAtATime);

// One model's readings from the room's poses in turn.
template <typename Model>
void SenseWith(benchmark::State& state, const Model& model) {
  const FloorWorld world = RandomRoom(1);
  const std::vector<Pose2d> poses = Poses();
  std::mt19937_64 rng(1);
  std::vector<RangeReading> r;
  std::size_t k = 0;
  for (auto _ : state) {
    model.Read(world, poses[k++ % poses.size()], rng, &r);
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["readings"] = static_cast<double>(r.size());
}

void BM_LaserSense(benchmark::State& state) {
  SenseWith(state, LaserModel(FullCircle()));
}
BENCHMARK(BM_LaserSense);

void BM_SonarSense(benchmark::State& state) { SenseWith(state, SonarModel()); }
BENCHMARK(BM_SonarSense);

void BM_InfraredSense(benchmark::State& state) { SenseWith(state, InfraredModel()); }
BENCHMARK(BM_InfraredSense);

}  // namespace
}  // namespace topocover::floorsim

BENCHMARK_MAIN();
