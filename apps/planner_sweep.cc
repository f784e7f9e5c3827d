#include "planner_sweep.h"

#include "topocover/controller/boustrophedon_oracle.h"
#include "topocover/controller/planner_factory.h"
#include "topocover/controller/topological_coverage.h"
#include "topocover/core/json_text.h"
#include "topocover/core/text_file.h"
#include "topocover/environment/environment_format.h"
#include "topocover/environment/random_environment.h"
#include "topocover/gridworld/occupancy_image.h"
#include "topocover/gridworld/simulation.h"

#include "gnuplot_figure.h"
#include "run_json.h"
#include "sim_job.h"
#include <boost/math/statistics/linear_regression.hpp>
#include <boost/math/statistics/univariate_statistics.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name, group;
  Result<WorldMap> map;
};

// One run; its summary JSON into `summary` when given.
SweepRow RunOne(const Case& c, const GridWorld& world, std::string_view planner_name,
                double sensor_range, long long max_steps, nlohmann::json* summary) {
  SimRobotOptions ro;
  ro.sensor_range_cells = sensor_range;
  SimRobot robot(world, ro);
  std::unique_ptr<CoveragePlanner> planner = MakePlannerOn(world, planner_name).value();
  SimulationOptions so;
  so.max_steps = max_steps;
  so.record_trace = false;
  const SimulationResult r = RunSimulation(world, *planner, robot, so);
  if (summary) {
    *summary =
        SummaryJson(RunInfo{c.name, std::string(planner_name), 1, sensor_range}, world, r,
                    dynamic_cast<const TopologicalCoverage*>(planner.get()));
    (*summary)["group"] = c.group;
  }
  SweepRow row;
  row.env = c.name;
  row.group = c.group;
  row.planner = std::string(planner_name);
  row.cells = r.stats.cells_reachable;
  row.c = r.stats.metrics.coverage;
  row.l0 = r.stats.metrics.l0.value_or(NAN);
  row.l = r.stats.metrics.l.value_or(NAN);
  row.steps = r.stats.steps;
  row.bumps = r.stats.bumps;
  row.finished = r.finished;
  row.failure = r.failure;
  if (const auto* oracle = dynamic_cast<const BoustrophedonOracle*>(planner.get())) {
    row.landmarks = oracle->cells();  // decomposition cells, for the oracle
  }
  if (const auto* topo = dynamic_cast<const TopologicalCoverage*>(planner.get())) {
    row.nodes = topo->map().NodeCount();
    row.edges = topo->map().EdgeCount();
    row.landmarks = topo->summary().splits + topo->summary().merges;
  }
  return row;
}

double Median(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values) {
    if (!std::isnan(x)) v.push_back(x);
  }
  return v.empty() ? NAN : boost::math::statistics::median(v.begin(), v.end());
}

std::vector<fs::path> FilesIn(const fs::path& dir, const char* extension) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == extension) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Result<std::vector<Case>> Cases(const PlannerSweepOptions& o) {
  std::vector<Case> cases;
  const fs::path envs = fs::path(o.datasets) / "environments";
  std::error_code ec;
  if (!fs::is_directory(envs, ec))
    return Error{"no folder environments/ in it", o.datasets};
  for (const fs::path& f : FilesIn(envs, ".env")) {
    Result<Environment> env = LoadEnvironmentFile(f.string());
    if (!env) return env.error();
    cases.push_back({f.stem().string(), "dataset", Rasterize(*env)});
  }
  for (int k = 0; k < o.random; ++k) {
    const std::uint64_t seed = o.random_seed + static_cast<std::uint64_t>(k);
    cases.push_back(
        {"random-" + std::to_string(seed), "random", Rasterize(RandomEnvironment(seed))});
  }
  if (o.floorplans) {
    OccupancyImageOptions io;
    io.cell_size_m = o.floorplan_cell_m;
    for (const fs::path& p : FilesIn(fs::path(o.datasets) / "floorplans", ".png"))
      cases.push_back(
          {p.stem().string(), "floorplan", LoadOccupancyImage(p.string(), io)});
  }
  return cases;
}

std::string Markdown(const PlannerSweep& sweep, const PlannerSweepOptions& o,
                     const std::string& trend) {
  const std::vector<SweepRow>& rows = sweep.rows;
  std::string md = fmt::format(
      "Sensor range {} cells; random bounce runs for the topological controller's step "
      "count.\n\n",
      o.sensor_range);
  md +=
      "| environment | cells | topological C | L0 | L | steps | nodes | edges | oracle "
      "C | oracle L | bounce C | bounce L |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t k = 0; k + 2 < rows.size(); k += 3) {
    const SweepRow &t = rows[k], &r = rows[k + 1], &b = rows[k + 2];
    if (t.group == "random") continue;
    md += fmt::format(
        "| {} | {} | {:.4f} | {:.3f} | {:.3f} | {} | {} | {} | {:.4f} | {:.3f} | {:.4f} "
        "| {:.2f} |\n",
        t.env, t.cells, t.c, t.l0, t.l, t.steps, t.nodes, t.edges, r.c, r.l, b.c, b.l);
  }
  md +=
      "\n| group | planner | runs | complete (C = 1) | with bumps | finished | median "
      "C | median L |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const char* group : {"dataset", "random", "floorplan"}) {
    for (std::string_view planner : kPlannerNames) {
      std::vector<double> cs, ls;
      int n = 0, complete = 0, bumped = 0, finished = 0;
      for (const SweepRow& r : rows) {
        if (r.group != group || r.planner != planner) continue;
        ++n;
        complete += r.c >= 1.0;
        bumped += r.bumps > 0;
        finished += r.finished;
        cs.push_back(r.c);
        ls.push_back(r.l);
      }
      if (n == 0) continue;
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {:.4f} | {:.3f} |\n", group,
                        planner, n, complete, bumped, finished, Median(cs), Median(ls));
    }
  }
  return md + trend;
}

}  // namespace

bool PlannerSweepOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (random < 0 || random > 100000) return fail("the random worlds must be 0 to 100000");
  if (!(floorplan_cell_m > 0) || !std::isfinite(floorplan_cell_m))
    return fail("the floor plans' cell size must be positive");
  if (!(sensor_range >= 1 && sensor_range <= 1000))
    return fail("the sensor range must be 1 to 1000 cells");
  return true;
}

Result<PlannerSweep> RunPlannerSweep(const PlannerSweepOptions& o,
                                     const std::function<void(int, int)>& progress) {
  if (std::string why; !o.IsValid(&why)) return Error{why, ""};
  Result<std::vector<Case>> cases = Cases(o);
  if (!cases) return cases.error();
  if (!o.runs_dir.empty()) {
    std::error_code ec;
    fs::create_directories(o.runs_dir, ec);
    if (ec) return Error{"cannot create the folder: " + ec.message(), o.runs_dir};
  }
  PlannerSweep sweep;
  const auto t0 = std::chrono::steady_clock::now();
  const int total = static_cast<int>(cases->size());
  for (int k = 0; k < total; ++k) {
    const Case& c = (*cases)[k];
    if (!c.map) return c.map.error();
    Result<GridWorld> world = GridWorld::Create(*c.map);
    if (!world) {
      sweep.skipped.push_back(c.name + ": " + world.error().ToString());
    } else {
      long long topo_steps = 0;
      for (std::string_view planner : kPlannerNames) {
        nlohmann::json summary;
        // Random bounce runs for the topological controller's step count.
        const long long budget =
            planner == "random-bounce" ? std::max(1LL, topo_steps) : 0;
        sweep.rows.push_back(RunOne(c, *world, planner, o.sensor_range, budget,
                                    o.runs_dir.empty() ? nullptr : &summary));
        if (planner == "topological") topo_steps = sweep.rows.back().steps;
        if (o.runs_dir.empty()) continue;
        const std::string file = (fs::path(o.runs_dir) / (c.group + "-" + c.name + "-" +
                                                          std::string(planner) + ".json"))
                                     .string();
        if (Status s = WriteTextFile(file, JsonText(summary, 2) + "\n"); !s)
          return s.error();
      }
    }
    if (progress) progress(k + 1, total);
  }
  sweep.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sweep;
}

Status WriteSweepTables(const PlannerSweep& sweep, const PlannerSweepOptions& o,
                        const std::string& dir, std::string* markdown) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{"cannot create the folder: " + ec.message(), dir};
  const fs::path folder(dir);
  std::string csv =
      "env,group,planner,cells_reachable,C,L0,L,steps,bumps,map_nodes,map_edges,"
      "landmarks,finished,failure\n";
  for (const SweepRow& r : sweep.rows) {
    csv +=
        fmt::format("{},{},{},{},{:.6f},{:.6f},{:.6f},{},{},{},{},{},{},\"{}\"\n", r.env,
                    r.group, r.planner, r.cells, r.c, r.l0, r.l, r.steps, r.bumps,
                    r.nodes, r.edges, r.landmarks, r.finished ? 1 : 0, r.failure);
  }
  if (Status s = WriteTextFile((folder / "planners.csv").string(), csv); !s) return s;
  // Path length against complexity: the topological controller on random worlds.
  std::vector<double> landmarks, cells, l;
  for (const SweepRow& r : sweep.rows) {
    if (r.group != "random" || r.planner != "topological" || std::isnan(r.l)) continue;
    landmarks.push_back(r.landmarks);
    cells.push_back(static_cast<double>(r.cells));
    l.push_back(r.l);
  }
  std::string trend;
  if (l.size() >= 3) {
    using boost::math::statistics::simple_ordinary_least_squares_with_R_squared;
    const auto [al, bl, r2l] = simple_ordinary_least_squares_with_R_squared(landmarks, l);
    const auto [ac, bc, r2c] = simple_ordinary_least_squares_with_R_squared(cells, l);
    trend = fmt::format(
        "\nTrend over {} random worlds (topological): L = {:.4f} + {:.5f} x landmarks "
        "(R^2 = {:.3f}); L = {:.4f} + {:.7f} x reachable cells (R^2 = {:.3f}).\n",
        l.size(), al, bl, r2l, ac, bc, r2c);
    const double top = *std::max_element(landmarks.begin(), landmarks.end());
    Figure figure;
    figure.title =
        fmt::format("Topological controller on {} random 50 x 50 worlds", l.size());
    figure.x_label = "landmarks per run (split + merge events)";
    figure.y_label = "normalised path length L";
    figure.series = {
        {"one run", FigureSeries::Style::kPoints, landmarks, l},
        {fmt::format("least squares: L = {:.3f} + {:.4f} x  (R² = {:.2f})", al, bl, r2l),
         FigureSeries::Style::kLine,
         {0.0, top},
         {al, al + bl * top}}};
    if (Status s = DrawFigure(figure, (folder / "complexity").string()); !s) return s;
  }
  *markdown = Markdown(sweep, o, trend);
  return WriteTextFile((folder / "planners.md").string(), *markdown);
}

}  // namespace topocover::cli
