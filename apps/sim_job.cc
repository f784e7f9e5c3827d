#include "sim_job.h"

#include "topocover/controller/topological_coverage.h"
#include "topocover/gridworld/map_image.h"
#include "topocover/gridworld/world_image.h"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>

namespace topocover::cli {
namespace {

std::string Ratio(const std::optional<double>& v) {
  return v ? fmt::format("{:.4f}", *v) : std::string("n/a (||Pm|| or C is 0)");
}

}  // namespace

bool SimJobOptions::IsValid(std::string* error) const {
  std::string why;
  if (!world.IsValid(&why) || !robot.IsValid(&why) || !simulation.IsValid(&why)) {
    if (error) *error = why;
    return false;
  }
  return true;
}

const TopologicalCoverage* SimJob::controller() const {
  return dynamic_cast<const TopologicalCoverage*>(planner.get());
}

std::string SimJob::BriefReport() const {
  const CoverageStats& s = result.stats;
  std::string out = fmt::format(
      "topocover sim: {} on {} ({} x {} cells), seed {}, sensor range {}\n", info.planner,
      info.env, world.width(), world.height(), info.seed, info.sensor_range);
  auto row = [&](const char* name, const std::string& value) {
    out += fmt::format("  {:<22}{:>10}\n", name, value);
  };
  row("cells reachable", std::to_string(s.cells_reachable));
  row("covered", std::to_string(s.covered));
  row("  never", std::to_string(s.never));
  row("  once", std::to_string(s.once));
  row("  twice", std::to_string(s.twice));
  row("  three or more", std::to_string(s.more));
  row("path length ||Pa||", fmt::format("{}", s.metrics.path_length) + " moves");
  row("minimal path ||Pm||", fmt::format("{}", s.metrics.minimal_path_length) + " moves");
  row("steps", std::to_string(s.steps));
  row("turns", std::to_string(s.turns));
  row("bumps", std::to_string(s.bumps));
  row("L0 = Pa/Pm", Ratio(s.metrics.l0));
  row("L  = Pa/(C Pm)", Ratio(s.metrics.l));
  row("C", fmt::format("{:.2f}%", 100.0 * s.metrics.coverage));
  if (result.finished) {
    out += "  finished              yes, coverage complete by the planner's judgement\n";
  } else if (result.failed) {
    out += fmt::format("  finished              NO: {}\n", result.failure);
  } else {
    out +=
        fmt::format("  finished              no: the step budget of {} ended the run\n",
                    result.max_steps);
  }
  row("time", fmt::format("{:.3f} s", seconds));
  return out;
}

Result<SimJob> RunSimJob(const SimJobOptions& options) {
  if (std::string why; !options.IsValid(&why)) return Error{why, ""};
  std::string source;
  Result<WorldMap> map = LoadWorldMap(options.world, &source);
  if (!map) return map.error();
  Result<GridWorld> world = GridWorld::Create(std::move(*map));
  if (!world) return world.error();
  Result<std::unique_ptr<CoveragePlanner>> planner =
      MakePlannerOn(*world, options.planner, options.seed);
  if (!planner) return planner.error();
  SimRobot robot(*world, options.robot);
  const auto t0 = std::chrono::steady_clock::now();
  SimulationResult result = RunSimulation(*world, **planner, robot, options.simulation);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunInfo info{source, std::string((*planner)->Name()), options.seed,
               options.robot.sensor_range_cells};
  Grid<std::uint32_t> visits = robot.visits();
  return SimJob{std::move(info),   std::move(*world), std::move(*planner),
                std::move(result), std::move(visits), seconds};
}

Result<std::unique_ptr<CoveragePlanner>> MakePlannerOn(const GridWorld& world,
                                                       std::string_view name,
                                                       std::uint64_t seed) {
  PlannerChoice choice;
  choice.name = name;
  choice.seed = seed;
  choice.known_obstacles = &world.obstacles();
  choice.start = world.start().cell;
  choice.start_heading = world.start().heading;
  return MakePlanner(choice);
}

Result<RunRecord> SimulateEnvironmentText(const std::string& text,
                                          const std::string& name) {
  SimJobOptions o;
  o.world.env_text = text;
  o.world.env_text_name = name;
  Result<SimJob> job = RunSimJob(o);
  if (!job) return job.error();
  return SimRunRecord(job->info, job->world, job->result, job->controller());
}

Status WriteSimFolder(const std::string& dir, const SimJob& job, RunRecord* record) {
  const TopologicalCoverage* controller = job.controller();
  RunRecord run = SimRunRecord(job.info, job.world, job.result, controller);
  if (Status s = WriteRunFolder(dir, run); !s) return s;
  if (record) *record = std::move(run);
  const std::filesystem::path folder(dir);
  if (Status s = WriteWorldImage((folder / "world.png").string(), job.world, job.visits,
                                 job.result.path);
      !s) {
    return s;
  }
  if (!controller) return OkStatus();
  std::vector<MapImageNode> nodes;
  std::vector<MapImageEdge> edges;
  MapInWorld(*controller, job.world, &nodes, &edges);
  return WriteMapImage((folder / "map.png").string(), job.world, nodes, edges);
}

}  // namespace topocover::cli
