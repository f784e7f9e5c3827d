// topocover sim: run a coverage planner on the grid simulator.
#include "topocover/controller/planner_factory.h"
#include "topocover/controller/topological_coverage.h"
#include "topocover/environment/default_environment.h"
#include "topocover/environment/environment_format.h"
#include "topocover/gridworld/occupancy_image.h"
#include "topocover/gridworld/simulation.h"
#include "topocover/gridworld/world_image.h"

#include "cli.h"
#include "report_html.h"
#include "run_json.h"
#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace topocover::cli {
namespace {

struct SimArgs {
  std::string env_file;
  std::string map_file;
  double resolution_m = 0.05;
  double cell_size_m = 0.055;
  std::string planner = "topological";
  std::uint64_t seed = 1;
  double sensor_range = 10.0;
  long long max_steps = 0;
  std::string out_dir;
  bool json = false;
};

int Fail(int code, const std::string& message) {
  std::cerr << "topocover sim: " << message << "\n";
  return code;
}

Result<WorldMap> LoadWorld(const SimArgs& a, std::string* source) {
  if (!a.map_file.empty()) {
    *source = a.map_file;
    const std::string ext = std::filesystem::path(a.map_file).extension().string();
    if (ext == ".yaml" || ext == ".yml") return LoadRosMapYaml(a.map_file, a.cell_size_m);
    OccupancyImageOptions o;
    o.resolution_m = a.resolution_m;
    o.cell_size_m = a.cell_size_m;
    return LoadOccupancyImage(a.map_file, o);
  }
  Result<Environment> env = a.env_file.empty()
                                ? ParseEnvironment(DefaultEnvironmentText(),
                                                   std::string(kDefaultEnvironmentName))
                                : LoadEnvironmentFile(a.env_file);
  if (!env) return env.error();
  *source = env->source;
  RasterOptions r;
  r.cell_size_mm = a.cell_size_m * 1000.0;
  return Rasterize(*env, r);
}

std::string Ratio(const std::optional<double>& v) {
  return v ? fmt::format("{:.4f}", *v) : std::string("n/a (||Pm|| or C is 0)");
}

void PrintTable(const RunInfo& info, const GridWorld& world, const SimulationResult& r,
                double seconds) {
  const CoverageStats& s = r.stats;
  fmt::print("topocover sim: {} on {} ({} x {} cells), seed {}, sensor range {}\n",
             info.planner, info.env, world.width(), world.height(), info.seed,
             info.sensor_range);
  fmt::print("  cells reachable       {:>10}\n", s.cells_reachable);
  fmt::print("  covered               {:>10}\n", s.covered);
  fmt::print("    never               {:>10}\n", s.never);
  fmt::print("    once                {:>10}\n", s.once);
  fmt::print("    twice               {:>10}\n", s.twice);
  fmt::print("    three or more       {:>10}\n", s.more);
  fmt::print("  path length ||Pa||    {:>10} moves\n", s.metrics.path_length);
  fmt::print("  minimal path ||Pm||   {:>10} moves\n", s.metrics.minimal_path_length);
  fmt::print("  steps                 {:>10}\n", s.steps);
  fmt::print("  turns                 {:>10}\n", s.turns);
  fmt::print("  bumps                 {:>10}\n", s.bumps);
  fmt::print("  L0 = Pa/Pm            {:>10}\n", Ratio(s.metrics.l0));
  fmt::print("  L  = Pa/(C Pm)        {:>10}\n", Ratio(s.metrics.l));
  fmt::print("  C                     {:>9.2f}%\n", 100.0 * s.metrics.coverage);
  if (r.finished) {
    fmt::print(
        "  finished              yes, coverage complete by the planner's judgement\n");
  } else if (r.failed) {
    fmt::print("  finished              NO: {}\n", r.failure);
  } else {
    fmt::print("  finished              no: the step budget of {} ended the run\n",
               r.max_steps);
  }
  fmt::print("  time                  {:>9.3f} s\n", seconds);
}

const TopologicalCoverage* AsTopological(const CoveragePlanner& planner) {
  if (const auto* t = dynamic_cast<const TopologicalCoverage*>(&planner)) return t;
  return nullptr;
}

Status WriteOutputs(const std::string& dir, const RunInfo& info, const GridWorld& world,
                    const SimulationResult& r, const Grid<std::uint32_t>& visits,
                    const TopologicalCoverage* controller) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create output folder: " + ec.message(), dir};
  if (Status s = WriteRunFolder(dir, SimRunRecord(info, world, r, controller)); !s)
    return s;
  if (Status s = WriteWorldImage((std::filesystem::path(dir) / "world.png").string(),
                                 world, visits, r.path);
      !s) {
    return s;
  }
  if (!controller) return OkStatus();
  std::vector<MapImageNode> nodes;
  std::vector<MapImageEdge> edges;
  MapInWorld(*controller, world, &nodes, &edges);
  return WriteMapImage((std::filesystem::path(dir) / "map.png").string(), world, nodes,
                       edges);
}

int RunSim(const SimArgs& a) {
  std::string source;
  Result<WorldMap> map = LoadWorld(a, &source);
  if (!map) return Fail(kExitBadInput, map.error().ToString());
  Result<GridWorld> world = GridWorld::Create(std::move(*map));
  if (!world) return Fail(kExitBadInput, world.error().ToString());
  SimRobotOptions robot_options;
  robot_options.sensor_range_cells = a.sensor_range;
  std::string why;
  if (!robot_options.IsValid(&why)) return Fail(kExitBadInput, "--sensor-range: " + why);
  SimulationOptions sim_options;
  sim_options.max_steps = a.max_steps;
  sim_options.record_trace = !a.out_dir.empty();
  if (!sim_options.IsValid(&why)) return Fail(kExitBadInput, why);
  PlannerChoice choice;
  choice.name = a.planner;
  choice.seed = a.seed;
  choice.known_obstacles = &world->obstacles();
  choice.start = world->start().cell;
  choice.start_heading = world->start().heading;
  Result<std::unique_ptr<CoveragePlanner>> planner = MakePlanner(choice);
  if (!planner) return Fail(kExitBadInput, "--planner: " + planner.error().message);

  SimRobot robot(*world, robot_options);
  const auto t0 = std::chrono::steady_clock::now();
  const SimulationResult result = RunSimulation(*world, **planner, robot, sim_options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const RunInfo info{source, std::string((*planner)->Name()), a.seed, a.sensor_range};
  if (a.json) {
    std::cout << SummaryJson(info, *world, result).dump(2) << "\n";
  } else {
    PrintTable(info, *world, result, seconds);
  }
  if (!a.out_dir.empty()) {
    if (Status s = WriteOutputs(a.out_dir, info, *world, result, robot.visits(),
                                AsTopological(**planner));
        !s) {
      return Fail(kExitFailure, s.error().ToString());
    }
  }
  return result.failed ? kExitFailure : kExitOk;
}

}  // namespace

Runner AddSimCommand(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* sim = app.add_subcommand(
      "sim",
      "Run a coverage planner on the grid simulator and print its coverage statistics");
  auto* env =
      sim->add_option("--env", args->env_file,
                      "Environment file in the text format (docs/environment-format.md); "
                      "default: the embedded 50 x 50 environment");
  auto* map = sim->add_option(
      "--map", args->map_file,
      "Occupancy image (PNG/PGM; free when >= 250) or ROS map_server YAML");
  env->excludes(map);
  sim->add_option("--resolution", args->resolution_m, "Metres per pixel of --map")
      ->capture_default_str();
  sim->add_option("--cell-size", args->cell_size_m,
                  "Metres per simulator cell, for --map and for `units mm` environments")
      ->capture_default_str();
  sim->add_option("--planner", args->planner,
                  "Coverage planner: topological, boustrophedon-oracle (reads the known "
                  "grid: the reference for L) or random-bounce")
      ->capture_default_str();
  sim->add_option("--seed", args->seed, "Seed of randomised planners")
      ->capture_default_str();
  sim->add_option("--sensor-range", args->sensor_range,
                  "Range of the 8 sensors, in cells")
      ->capture_default_str();
  sim->add_option("--max-steps", args->max_steps,
                  "Budget of motion commands; 0 = 20 x reachable cells + 1000")
      ->capture_default_str();
  sim->add_option("--out", args->out_dir,
                  "Folder to write world.png, map.png, run.json and report.html (the "
                  "browser viewer) into");
  sim->add_flag("--json", args->json, "Print one JSON object instead of the table");
  return [args]() { return RunSim(*args); };
}

}  // namespace topocover::cli
