// topocover compare: the planners side by side on every environment of a dataset
// folder, on seeded random environments and on floor plans; writes the tables and
// the path-length-versus-complexity figure of docs/results.md.
#include "cli.h"
#include "planner_sweep.h"
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct CompareArgs {
  PlannerSweepOptions sweep;
  std::string out_dir = "out/compare";
};

int RunCompare(const CompareArgs& a) {
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  Result<PlannerSweep> sweep = RunPlannerSweep(a.sweep, [&](int done, int total) {
    if (!tty) return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << fmt::format("\r{} / {} environments, {:.1f} s, ETA {:.0f} s   ", done,
                             total, s, s / done * (total - done));
  });
  if (tty) std::cerr << "\n";
  if (!sweep) {
    std::cerr << "topocover compare: " << sweep.error().ToString() << "\n";
    return kExitBadInput;
  }
  for (const std::string& s : sweep->skipped)
    std::cerr << "topocover compare: " << s << " (skipped)\n";
  std::cerr << fmt::format("{} runs in {:.1f} s\n", sweep->rows.size(), sweep->seconds);
  std::string markdown;
  if (Status s = WriteSweepTables(*sweep, a.sweep, a.out_dir, &markdown); !s) {
    std::cerr << "topocover compare: --out: " << s.error().ToString() << "\n";
    return kExitFailure;
  }
  std::cout << markdown;
  return kExitOk;
}

}  // namespace

Runner AddCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  PlannerSweepOptions& o = args->sweep;
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Run the topological controller, the oracle and random bounce on every "
      "environment and write tables and the path length/complexity figure");
  cmd->add_option("--datasets", o.datasets, "Folder with environments/ and floorplans/")
      ->capture_default_str();
  cmd->add_option("--random", o.random, "How many seeded random 50 x 50 environments")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--random-seed", o.random_seed, "Seed of the first random environment")
      ->capture_default_str();
  cmd->add_option("--floorplan-cell", o.floorplan_cell_m,
                  "Metres per cell for floor plans")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("!--no-floorplans", o.floorplans, "Leave the floor plans out");
  cmd->add_option("--sensor-range", o.sensor_range, "Sensor range in cells")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--out", args->out_dir,
                  "Folder for planners.csv, planners.md, complexity.png and .pdf (with "
                  "the gnuplot script that draws them)")
      ->capture_default_str();
  return [args]() { return RunCompare(*args); };
}

}  // namespace topocover::cli
