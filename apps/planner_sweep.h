// The planners side by side: the topological controller, the boustrophedon oracle and
// random bounce (for the controller's step count) on every environment of a dataset
// folder, on seeded random environments and on floor plans; the tables and the
// path-length-versus-complexity figure of docs/results.md.
#pragma once

#include "topocover/core/error.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace topocover::cli {

struct PlannerSweepOptions {
  std::string datasets = "datasets";  // with environments/*.env and floorplans/*.png
  int random = 200;                   // seeded random 50 x 50 environments
  std::uint64_t random_seed = 1;      // of the first
  bool floorplans = true;
  double floorplan_cell_m = 0.3;  // metres per cell for floor plans
  double sensor_range = 10.0;     // cells
  // When set, every run's summary (`topocover sim --json`'s, with its "group") is
  // written there as GROUP-ENV-PLANNER.json, for `topocover compare RESULT...`.
  std::string runs_dir;

  bool IsValid(std::string* error) const;
};

// One planner's run on one environment.
struct SweepRow {
  std::string env, group, planner;  // group: dataset, random or floorplan
  long long cells = 0;              // reachable
  double c = 0, l0 = 0, l = 0;      // NaN where undefined
  long long steps = 0, bumps = 0;
  std::size_t nodes = 0, edges = 0;  // the controller's map
  int landmarks = 0;  // split + merge events; the oracle's decomposition cells
  bool finished = false;
  std::string failure;
};

struct PlannerSweep {
  std::vector<SweepRow> rows;        // three per environment: topological, oracle, bounce
  std::vector<std::string> skipped;  // environments with no world, and why
  double seconds = 0;
};

// `progress(done, total)` after each environment. Errors name the file at fault (or
// the runs folder that cannot be written).
Result<PlannerSweep> RunPlannerSweep(const PlannerSweepOptions& options,
                                     const std::function<void(int, int)>& progress);

// DIR/planners.csv (every run), planners.md (per-environment and per-group tables,
// the trend of L over complexity) and complexity.{png,pdf} (with its .gp and .dat).
// The Markdown text is also returned through `markdown`.
Status WriteSweepTables(const PlannerSweep& sweep, const PlannerSweepOptions& options,
                        const std::string& dir, std::string* markdown);

}  // namespace topocover::cli
