// topocover compare: the planners side by side on every environment of a dataset
// folder, on seeded random environments and on floor plans; writes the tables and
// the path-length-versus-complexity figure of docs/results.md.
#include "cli.h"
#include "planner_sweep.h"
#include "progress.h"
#include "run_comparison.h"
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct CompareArgs {
  PlannerSweepOptions sweep;
  std::vector<std::string> results;
  ComparisonOptions comparison;
  std::string out_dir = "out/compare";
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover compare: " << m << "\n";
  return code;
}

// Runs already made, compared by a field.
int CompareResults(const CompareArgs& a) {
  if (std::string why; !a.comparison.IsValid(&why))
    return Fail(kExitBadInput, "--group-by, --metric: " + why);
  Result<std::vector<RunDocument>> runs = LoadRunDocuments(a.results);
  if (!runs) return Fail(kExitBadInput, runs.error().ToString());
  const RunComparison c = CompareRuns(*runs, a.comparison);
  for (const std::string& m : c.metrics) {
    if (std::none_of(c.summaries.begin(), c.summaries.end(),
                     [&](const GroupSummary& s) { return s.metric == m; }))
      Fail(0, "warning: --metric " + m + ": no run has it");
  }
  if (Status s = WriteComparison(c, a.out_dir); !s)
    return Fail(kExitFailure, "--out: " + s.error().ToString());
  std::cout << c.Markdown();
  return kExitOk;
}

int RunCompare(const CompareArgs& a) {
  if (!a.results.empty()) return CompareResults(a);
  const bool tty = ProgressShown();
  const auto t0 = std::chrono::steady_clock::now();
  Result<PlannerSweep> sweep = RunPlannerSweep(a.sweep, [&](int done, int total) {
    if (tty)
      ShowProgress(
          done, total,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          "environments");
  });
  if (tty) std::cerr << "\n";
  if (!sweep) return Fail(kExitBadInput, sweep.error().ToString());
  for (const std::string& s : sweep->skipped)
    std::cerr << "topocover compare: " << s << " (skipped)\n";
  std::cerr << fmt::format("{} runs in {:.1f} s\n", sweep->rows.size(), sweep->seconds);
  std::string markdown;
  if (Status s = WriteSweepTables(*sweep, a.sweep, a.out_dir, &markdown); !s)
    return Fail(kExitFailure, "--out: " + s.error().ToString());
  std::cout << markdown;
  return kExitOk;
}

}  // namespace

Runner AddCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  PlannerSweepOptions& o = args->sweep;
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Compare runs already made (RESULT...: folders or JSON files of sim, khepera, "
      "evaluate or metrics) by a field: tables and box plots per metric, C(t) overlaid, "
      "one HTML page; without RESULT, run the topological controller, the oracle and "
      "random bounce on every environment and write tables and the L/complexity figure");
  cmd->add_option("results", args->results,
                  "Folders (with run.json or metrics.json) or JSON files to compare");
  cmd->add_option("--group-by", args->comparison.group_by,
                  "With RESULT: the field naming a run's group (planner, env, a.b, ...)")
      ->capture_default_str();
  cmd->add_option("--metric", args->comparison.metrics,
                  "With RESULT: a field to compare (repeat; default C, L, L0, path "
                  "length, productive and transit path, overlap ratio, turns, rotation, "
                  "times to 50, 90 and 99%)");
  cmd->add_option("--datasets", o.datasets, "Folder with environments/ and floorplans/")
      ->capture_default_str();
  cmd->add_option("--random", o.random, "How many seeded random 50 x 50 environments")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--random-seed", o.random_seed, "Seed of the first random environment")
      ->capture_default_str()
      ->check(Seed());
  cmd->add_option("--floorplan-cell", o.floorplan_cell_m,
                  "Metres per cell for floor plans")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("!--no-floorplans", o.floorplans, "Leave the floor plans out");
  cmd->add_option("--runs", o.runs_dir,
                  "The sweep also writes every run's summary JSON into this folder "
                  "(GROUP-ENV-PLANNER.json), to compare with RESULT...");
  cmd->add_option("--sensor-range", o.sensor_range, "Sensor range in cells")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option(
         "--out", args->out_dir,
         "Folder for comparison.{csv,md,tex,html} and the figures (with RESULT), or "
         "planners.csv, planners.md, complexity.png and .pdf (the sweep); every "
         "figure with the gnuplot script that draws it")
      ->capture_default_str();
  return [args]() { return RunCompare(*args); };
}

}  // namespace topocover::cli
