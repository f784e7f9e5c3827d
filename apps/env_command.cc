// topocover env: check an environment file as the simulator reads it, or print a
// seeded random one.
#include "topocover/core/json_text.h"
#include "topocover/environment/environment_format.h"
#include "topocover/environment/random_arena.h"
#include "topocover/environment/random_environment.h"
#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/world_map.h"

#include "cli.h"
#include <fmt/core.h>

#include <iostream>
#include <memory>
#include <optional>

namespace topocover::cli {
namespace {

struct EnvArgs {
  std::string file;
  std::optional<std::uint64_t> random_seed;
  std::optional<std::uint64_t> arena_seed;
  int side = 50;
  double cell_size_m = 0.055;
  bool json = false;
};

int Fail(const std::string& message) {
  std::cerr << "topocover env: " << message << "\n";
  return kExitBadInput;
}

int RunEnv(const EnvArgs& a) {
  if (a.random_seed) {
    std::cout << WriteEnvironment(
        RandomEnvironment(*a.random_seed, RandomEnvironmentOptions::Scaled(a.side)));
    return kExitOk;
  }
  if (a.arena_seed) {
    const RandomArena arena = MakeRandomArena(*a.arena_seed);
    if (a.json) {
      nlohmann::json j = EnvironmentJson(arena.env);
      j["kind"] = arena.kind;
      std::cout << JsonText(j, 2) << "\n";
    } else {
      std::cout << "# A generated Khepera arena (topocover env --random-arena "
                << *a.arena_seed << "): " << arena.kind << "\n"
                << WriteEnvironment(arena.env);
    }
    return kExitOk;
  }
  if (a.file.empty()) return Fail("give a FILE, --random SEED or --random-arena SEED");
  Result<Environment> env = LoadEnvironmentFile(a.file);
  if (!env) return Fail(env.error().ToString());
  RasterOptions raster;
  raster.cell_size_mm = a.cell_size_m * 1000.0;
  Result<WorldMap> map = Rasterize(*env, raster);
  if (!map) return Fail(map.error().ToString());
  Result<GridWorld> world = GridWorld::Create(std::move(*map));
  if (!world) return Fail(world.error().ToString());
  const WorldCensus n = CountCells(*world);
  if (!a.json) {
    std::cout << WriteEnvironment(*env);
    fmt::print("# {} x {} cells: {} obstacle, {} the robot may stand on, {} reachable\n",
               world->width(), world->height(), n.obstacle, n.standable, n.reachable);
    return kExitOk;
  }
  nlohmann::json j = EnvironmentJson(*env);
  j["file"] = a.file;
  j["grid"] = {{"width", world->width()}, {"height", world->height()}};
  j["obstacle_cells"] = n.obstacle;
  j["standable_cells"] = n.standable;
  j["reachable_cells"] = n.reachable;
  j["start"] = {{"x", world->start().cell.i},
                {"y", world->start().cell.j},
                {"heading", std::string(ToString(world->start().heading))}};
  std::cout << JsonText(j, 2) << "\n";
  return kExitOk;
}

}  // namespace

Runner AddEnvCommand(CLI::App& app) {
  auto env = std::make_shared<EnvArgs>();
  CLI::App* n = app.add_subcommand(
      "env",
      "Check an environment file as the simulator reads it: its canonical text, "
      "shapes and cell counts");
  auto* file = n->add_option("file", env->file, "Environment file");
  auto* random = n->add_option("--random", env->random_seed,
                               "Print a seeded random environment of lines and circles "
                               "instead (the generator of docs/results.md)");
  random->check(Seed());
  random->excludes(file);
  auto* arena =
      n->add_option("--random-arena", env->arena_seed,
                    "Print a seeded Khepera-scale arena in millimetres instead "
                    "(polygons with walls at any angle, regular polygons, boxes at "
                    "any rotation and cylinders, passages; docs/khepera.md)");
  arena->check(Seed());
  arena->excludes(file)->excludes(random);
  n->add_option("--side", env->side,
                "Grid side for --random, cells (obstacles scale with the area)")
      ->capture_default_str()
      ->check(CLI::Range(3, kMaxGridSideCells));
  n->add_option("--cell-size", env->cell_size_m, "Metres per cell for `units mm` files")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  n->add_flag("--json", env->json, "Print JSON (shapes, counts, canonical text)");
  return [env]() { return RunEnv(*env); };
}

}  // namespace topocover::cli
