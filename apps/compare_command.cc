// topocover compare: the planners side by side on every environment of a dataset
// folder, on seeded random environments and on floor plans; writes the tables and
// the path-length-versus-complexity plot of docs/results.md.
#include "topocover/controller/boustrophedon_oracle.h"
#include "topocover/controller/planner_factory.h"
#include "topocover/controller/topological_coverage.h"
#include "topocover/environment/environment_format.h"
#include "topocover/environment/random_environment.h"
#include "topocover/gridworld/occupancy_image.h"
#include "topocover/gridworld/simulation.h"

#include "cli.h"
#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::string datasets = "datasets";
  int random = 200;
  std::uint64_t random_seed = 1;
  double floorplan_cell_m = 0.3;
  bool floorplans = true;
  double sensor_range = 10.0;
  std::string out_dir = "out/compare";
};

struct Row {
  std::string env, group, planner;
  long long cells = 0;
  double c = 0, l0 = 0, l = 0;
  long long steps = 0, bumps = 0;
  std::size_t nodes = 0, edges = 0;
  int landmarks = 0;
  bool finished = false;
  std::string failure;
};

struct Case {
  std::string name, group;
  Result<WorldMap> map;
};

Row RunOne(const Case& c, const GridWorld& world, const std::string& planner_name,
           double sensor_range, long long max_steps) {
  SimRobotOptions ro;
  ro.sensor_range_cells = sensor_range;
  SimRobot robot(world, ro);
  PlannerChoice choice;
  choice.name = planner_name;
  choice.known_obstacles = &world.obstacles();
  choice.start = world.start().cell;
  choice.start_heading = world.start().heading;
  std::unique_ptr<CoveragePlanner> planner = MakePlanner(choice).value();
  const auto* topo = dynamic_cast<const TopologicalCoverage*>(planner.get());
  SimulationOptions so;
  so.max_steps = max_steps;
  so.record_trace = false;
  const SimulationResult r = RunSimulation(world, *planner, robot, so);
  Row row;
  row.env = c.name;
  row.group = c.group;
  row.planner = planner_name;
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
  if (topo) {
    row.nodes = topo->map().NodeCount();
    row.edges = topo->map().EdgeCount();
    row.landmarks = topo->summary().splits + topo->summary().merges;
  }
  return row;
}

double Median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }),
          v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Least squares y = a + b x; r2 the coefficient of determination.
void Fit(const std::vector<double>& x, const std::vector<double>& y, double* a, double* b,
         double* r2) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  const double den = n * sxx - sx * sx;
  *b = den != 0 ? (n * sxy - sx * sy) / den : 0;
  *a = (sy - *b * sx) / n;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double f = *a + *b * x[k];
    ss_res += (y[k] - f) * (y[k] - f);
    ss_tot += (y[k] - sy / n) * (y[k] - sy / n);
  }
  *r2 = ss_tot > 0 ? 1 - ss_res / ss_tot : 0;
}

void Plot(const std::string& path, const std::vector<double>& x,
          const std::vector<double>& y, double a, double b, const std::string& xlabel) {
  const int w = 720, h = 480, m = 60;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const double xmax = std::max(1.0, *std::max_element(x.begin(), x.end()));
  const double ymin = 0.9,
               ymax = std::max(1.6, *std::max_element(y.begin(), y.end()) + 0.05);
  auto P = [&](double xv, double yv) {
    return cv::Point(m + static_cast<int>((w - 2 * m) * xv / xmax),
                     h - m - static_cast<int>((h - 2 * m) * (yv - ymin) / (ymax - ymin)));
  };
  cv::line(img, P(0, ymin), P(xmax, ymin), cv::Scalar(0, 0, 0), 1);
  cv::line(img, P(0, ymin), P(0, ymax), cv::Scalar(0, 0, 0), 1);
  for (double yv = 1.0; yv <= ymax; yv += 0.1) {
    cv::line(img, P(0, yv), P(xmax, yv), cv::Scalar(230, 230, 230), 1);
    cv::putText(img, fmt::format("{:.1f}", yv), P(0, yv) + cv::Point(-40, 4),
                cv::FONT_HERSHEY_PLAIN, 1.0, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (int k = 0; k <= 5; ++k) {
    const double xv = xmax * k / 5;
    cv::putText(img, fmt::format("{:.0f}", xv), P(xv, ymin) + cv::Point(-8, 20),
                cv::FONT_HERSHEY_PLAIN, 1.0, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    cv::circle(img, P(x[k], std::min(y[k], ymax)), 3, cv::Scalar(200, 90, 0), cv::FILLED,
               cv::LINE_AA);
  }
  cv::line(img, P(0, a), P(xmax, a + b * xmax), cv::Scalar(0, 0, 220), 2, cv::LINE_AA);
  cv::putText(img, xlabel, cv::Point(w / 2 - 120, h - 15), cv::FONT_HERSHEY_PLAIN, 1.2,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, fmt::format("L = {:.4f} + {:.5f} x", a, b), cv::Point(m + 10, 25),
              cv::FONT_HERSHEY_PLAIN, 1.2, cv::Scalar(0, 0, 220), 1, cv::LINE_AA);
  cv::imwrite(path, img);
}

int RunCompare(const CompareArgs& a) {
  std::vector<Case> cases;
  const fs::path envs = fs::path(a.datasets) / "environments";
  std::error_code ec;
  if (!fs::is_directory(envs, ec)) {
    std::cerr << "topocover compare: no folder " << envs.string() << " (--datasets)\n";
    return kExitBadInput;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(envs)) {
    if (e.path().extension() == ".env") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    Result<Environment> env = LoadEnvironmentFile(f.string());
    if (!env) {
      std::cerr << "topocover compare: " << env.error().ToString() << "\n";
      return kExitBadInput;
    }
    cases.push_back({f.stem().string(), "dataset", Rasterize(*env)});
  }
  for (int k = 0; k < a.random; ++k) {
    const std::uint64_t seed = a.random_seed + static_cast<std::uint64_t>(k);
    cases.push_back(
        {"random-" + std::to_string(seed), "random", Rasterize(RandomEnvironment(seed))});
  }
  if (a.floorplans) {
    const fs::path plans = fs::path(a.datasets) / "floorplans";
    std::vector<fs::path> pngs;
    for (const auto& e : fs::directory_iterator(plans, ec)) {
      if (e.path().extension() == ".png") pngs.push_back(e.path());
    }
    std::sort(pngs.begin(), pngs.end());
    OccupancyImageOptions o;
    o.cell_size_m = a.floorplan_cell_m;
    for (const fs::path& p : pngs)
      cases.push_back(
          {p.stem().string(), "floorplan", LoadOccupancyImage(p.string(), o)});
  }
  fs::create_directories(a.out_dir, ec);
  if (ec) {
    std::cerr << "topocover compare: cannot create " << a.out_dir << ": " << ec.message()
              << "\n";
    return kExitFailure;
  }
  std::vector<Row> rows;
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    if (!c.map) {
      std::cerr << "topocover compare: " << c.map.error().ToString() << "\n";
      return kExitBadInput;
    }
    Result<GridWorld> world = GridWorld::Create(*c.map);
    if (!world) {
      std::cerr << "topocover compare: " << c.name << ": " << world.error().ToString()
                << " (skipped)\n";
      continue;
    }
    const Row topo = RunOne(c, *world, "topological", a.sensor_range, 0);
    rows.push_back(topo);
    rows.push_back(RunOne(c, *world, "boustrophedon-oracle", a.sensor_range, 0));
    rows.push_back(
        RunOne(c, *world, "random-bounce", a.sensor_range, std::max(1LL, topo.steps)));
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (tty) {
      std::cerr << fmt::format("\r{} / {} environments, {:.1f} s, ETA {:.0f} s   ", k + 1,
                               cases.size(), s, s / (k + 1) * (cases.size() - k - 1));
    }
  }
  std::cerr << fmt::format(
      "{}{} environments in {:.1f} s\n", tty ? "\n" : "", cases.size(),
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  // CSV of every run.
  std::ofstream csv(fs::path(a.out_dir) / "planners.csv");
  csv << "env,group,planner,cells_reachable,C,L0,L,steps,bumps,map_nodes,map_edges,"
         "landmarks,finished,failure\n";
  for (const Row& r : rows) {
    csv << fmt::format("{},{},{},{},{:.6f},{:.6f},{:.6f},{},{},{},{},{},{},\"{}\"\n",
                       r.env, r.group, r.planner, r.cells, r.c, r.l0, r.l, r.steps,
                       r.bumps, r.nodes, r.edges, r.landmarks, r.finished ? 1 : 0,
                       r.failure);
  }
  // Markdown: per-environment table for datasets and floor plans, summary for all.
  std::ofstream md(fs::path(a.out_dir) / "planners.md");
  md << fmt::format(
      "Sensor range {} cells; random bounce runs for the topological controller's step "
      "count.\n\n",
      a.sensor_range);
  md << "| environment | cells | topological C | L0 | L | steps | nodes | edges | oracle "
        "C | oracle L | bounce C | bounce L |\n";
  md << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t k = 0; k + 2 < rows.size(); k += 3) {
    const Row &t = rows[k], &o = rows[k + 1], &b = rows[k + 2];
    if (t.group == "random") continue;
    md << fmt::format(
        "| {} | {} | {:.4f} | {:.3f} | {:.3f} | {} | {} | {} | {:.4f} | {:.3f} | {:.4f} "
        "| {:.2f} |\n",
        t.env, t.cells, t.c, t.l0, t.l, t.steps, t.nodes, t.edges, o.c, o.l, b.c, b.l);
  }
  md << "\n| group | planner | runs | complete (C = 1) | with bumps | finished | median "
        "C | median L |\n";
  md << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const char* group : {"dataset", "random", "floorplan"}) {
    for (const char* planner : {"topological", "boustrophedon-oracle", "random-bounce"}) {
      std::vector<double> cs, ls;
      int n = 0, complete = 0, bumped = 0, finished = 0;
      for (const Row& r : rows) {
        if (r.group != group || r.planner != planner) continue;
        ++n;
        complete += r.c >= 1.0;
        bumped += r.bumps > 0;
        finished += r.finished;
        cs.push_back(r.c);
        ls.push_back(r.l);
      }
      if (n == 0) continue;
      md << fmt::format("| {} | {} | {} | {} | {} | {} | {:.4f} | {:.3f} |\n", group,
                        planner, n, complete, bumped, finished, Median(cs), Median(ls));
    }
  }
  // Path length against complexity, topological controller on random worlds.
  std::vector<double> xl, xc, y;
  for (const Row& r : rows) {
    if (r.group != "random" || r.planner != "topological" || std::isnan(r.l)) continue;
    xl.push_back(r.landmarks);
    xc.push_back(static_cast<double>(r.cells));
    y.push_back(r.l);
  }
  if (y.size() >= 2) {
    double al, bl, r2l, ac, bc, r2c;
    Fit(xl, y, &al, &bl, &r2l);
    Fit(xc, y, &ac, &bc, &r2c);
    Plot((fs::path(a.out_dir) / "complexity.png").string(), xl, y, al, bl,
         "landmarks (split + merge events) per run");
    md << fmt::format(
        "\nTrend over {} random worlds (topological): L = {:.4f} + {:.5f} x landmarks "
        "(R^2 = {:.3f}); L = {:.4f} + {:.7f} x reachable cells (R^2 = {:.3f}).\n",
        y.size(), al, bl, r2l, ac, bc, r2c);
  }
  md.close();
  csv.close();
  if (!md || !csv) {
    std::cerr << "topocover compare: cannot write the tables in " << a.out_dir << "\n";
    return kExitFailure;
  }
  std::cout << std::ifstream(fs::path(a.out_dir) / "planners.md").rdbuf();
  return kExitOk;
}

}  // namespace

Runner AddCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Run the topological controller, the oracle and random bounce on every "
      "environment and write tables and the path length/complexity plot");
  cmd->add_option("--datasets", args->datasets,
                  "Folder with environments/ and floorplans/")
      ->capture_default_str();
  cmd->add_option("--random", args->random, "How many seeded random 50 x 50 environments")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--random-seed", args->random_seed,
                  "Seed of the first random environment")
      ->capture_default_str();
  cmd->add_option("--floorplan-cell", args->floorplan_cell_m,
                  "Metres per cell for floor plans")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("!--no-floorplans", args->floorplans, "Leave the floor plans out");
  cmd->add_option("--sensor-range", args->sensor_range, "Sensor range in cells")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--out", args->out_dir,
                  "Folder for planners.csv, planners.md, complexity.png")
      ->capture_default_str();
  return [args]() { return RunCompare(*args); };
}

}  // namespace topocover::cli
