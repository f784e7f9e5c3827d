// topocover sim: run a coverage planner on the grid simulator.
#include "topocover/core/json_text.h"

#include "cli.h"
#include "floor_sim.h"
#include "sensor_flags.h"
#include "sim_job.h"
#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct SimArgs {
  SimJobOptions job;
  FloorSimOptions floor;  // with --arena
  std::string out_dir;
  bool json = false;
};

// --arena: the continuous floor, with the sensor type asked for.
int RunFloor(SimArgs a) {
  if (a.job.planner != "topological") {
    std::cerr << "topocover sim: --planner: only the topological controller runs on "
                 "--arena's continuous floor\n";
    return kExitBadInput;
  }
  if (a.job.simulation.max_steps > 0) a.floor.max_steps = a.job.simulation.max_steps;
  a.floor.map_resolution_m = a.job.world.resolution_m;
  a.floor.map_cell_m = a.job.world.cell_size_m;
  Result<FloorSimResult> r = RunFloorSim(a.floor);
  if (!r) {
    std::cerr << "topocover sim: " << r.error().ToString() << "\n";
    return kExitBadInput;
  }
  if (a.json) {
    std::cout << JsonText(r->json, 2) << "\n";
  } else {
    const nlohmann::json& j = r->json;
    std::cout << fmt::format(
        "topocover sim: {} ({} sensor)\n  C {:.2f}%  L {}  contacts {}  steps {}  "
        "({:.2f} s)\n",
        r->reason, a.floor.sensor.type, 100 * j["C"].get<double>(),
        j["L"].is_number() ? fmt::format("{:.3f}", j["L"].get<double>()) : "n/a",
        r->contacts, r->steps, r->seconds);
  }
  if (!a.out_dir.empty()) {
    if (Status s = WriteFloorSimFolder(a.out_dir, *r); !s) {
      std::cerr << "topocover sim: --out: " << s.error().ToString() << "\n";
      return kExitFailure;
    }
  }
  return r->finished ? kExitOk : kExitFailure;
}

int RunSim(SimArgs a) {
  if (!a.floor.arena_file.empty()) return RunFloor(std::move(a));
  a.job.simulation.record_trace = !a.out_dir.empty();
  Result<SimJob> job = RunSimJob(a.job);
  if (!job) {
    std::cerr << "topocover sim: " << job.error().ToString() << "\n";
    return kExitBadInput;
  }
  if (a.json) {
    std::cout << JsonText(
                     SummaryJson(job->info, job->world, job->result, job->controller()),
                     2)
              << "\n";
  } else {
    std::cout << job->BriefReport();
  }
  if (!a.out_dir.empty()) {
    if (Status s = WriteSimFolder(a.out_dir, *job); !s) {
      std::cerr << "topocover sim: --out: " << s.error().ToString() << "\n";
      return kExitFailure;
    }
  }
  return job->result.failed ? kExitFailure : kExitOk;
}

}  // namespace

Runner AddSimCommand(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  SimJobOptions& o = args->job;
  CLI::App* sim = app.add_subcommand(
      "sim",
      "Run a coverage planner on the grid simulator and print its coverage statistics");
  auto* env =
      sim->add_option("--env", o.world.env_file,
                      "Environment file in the text format (docs/environment-format.md); "
                      "default: the embedded 50 x 50 environment");
  auto* map = sim->add_option(
      "--map", o.world.map_file,
      "Occupancy image (PNG/PGM; free when >= 250) or ROS map_server YAML");
  env->excludes(map);
  FloorSimOptions& f = args->floor;
  auto* arena = sim->add_option(
      "--arena", f.arena_file,
      "Arena in millimetres with a start (docs/environment-format.md), an environment in "
      "cells with --cell-mm, or an occupancy image / ROS map YAML read at --resolution "
      "into cells of --cell-size with --cell-mm: the topological controller on the "
      "continuous floor, a disc robot carrying --sensor (docs/sensors.md)");
  arena->excludes(env)->excludes(map);
  auto need_arena = [&](CLI::Option* opt) { opt->needs(arena); };
  need_arena(sim->add_option("--sensor", f.sensor.type,
                             "With --arena, the sensor type (docs/sensors.md)")
                 ->capture_default_str()
                 ->check(CLI::IsMember({"laser", "sonar", "ir", "grid"})));
  need_arena(sim->add_option("--cell-mm", f.cell_mm,
                             "With --arena in cells: millimetres per cell (55: a Khepera "
                             "body a cell)")
                 ->check(CLI::Range(1.0, 10000.0)));
  need_arena(sim->add_option("--body-mm", f.robot.body_diameter_mm,
                             "With --arena, the body's diameter")
                 ->capture_default_str()
                 ->check(CLI::Range(1.0, 2000.0)));
  AddSensorModelFlags(sim, &f.sensor, need_arena);
  need_arena(
      sim->add_option("--odometry-noise", f.robot.distance_noise,
                      "Relative error of each move's length as the odometry reads it")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 0.5)));
  need_arena(sim->add_option("--turn-noise-deg", f.robot.turn_noise_deg,
                             "Error of each 90 degree turn, one standard deviation (of a "
                             "turn by another angle, in proportion)")
                 ->capture_default_str()
                 ->check(CLI::Range(0.0, 45.0)));
  need_arena(sim->add_option("--wall-gap", f.motion.wall_gap,
                             "With --arena, the gap kept between the body and a wall "
                             "it follows, mm (the Khepera trials' 8 by default)")
                 ->capture_default_str()
                 ->check(CLI::Range(0.0, 45.0)));
  need_arena(sim->add_option("--band-passes", f.motion.band_passes,
                             "With --arena, drive back along the obstacle beside a strip "
                             "where the side sensor says the band between them is wider "
                             "than a tenth of a strip step (true/false)")
                 ->capture_default_str());
  need_arena(sim->add_option("--join-walls", f.motion.join_along_walls,
                             "With --arena, reach the next strip along a wall the strip "
                             "ends step back along (true/false)")
                 ->capture_default_str());
  need_arena(sim->add_option("--noise-seed", f.robot.seed,
                             "Seed of the sensor and odometry noise")
                 ->capture_default_str()
                 ->check(Seed()));
  sim->add_option("--resolution", o.world.resolution_m, "Metres per pixel of --map")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sim->add_option("--cell-size", o.world.cell_size_m,
                  "Metres per simulator cell, for --map and for `units mm` environments")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sim->add_option("--planner", o.planner,
                  "Coverage planner: topological, boustrophedon-oracle (reads the known "
                  "grid: the reference for L) or random-bounce")
      ->capture_default_str()
      ->check(CLI::IsMember(
          std::vector<std::string>(kPlannerNames.begin(), kPlannerNames.end())));
  sim->add_option("--seed", o.seed, "Seed of randomised planners")
      ->capture_default_str()
      ->check(Seed());
  sim->add_option("--sensor-range", o.robot.sensor_range_cells,
                  "Range of the 8 sensors, in cells")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  sim->add_option("--max-steps", o.simulation.max_steps,
                  "Budget of motion commands; 0 = 20 x reachable cells + 1000")
      ->capture_default_str()
      ->check(CLI::Range(0LL, kMaxSimulationSteps));
  sim->add_option("--out", args->out_dir,
                  "Folder to write world.png, map.png, run.json and report.html (the "
                  "browser viewer) into");
  sim->add_flag("--json", args->json, "Print one JSON object instead of the table");
  return [args]() { return RunSim(*args); };
}

}  // namespace topocover::cli
