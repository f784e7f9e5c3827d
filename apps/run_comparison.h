// Runs compared: the JSON documents of many runs (`topocover sim --json` or
// run.json, `topocover evaluate`'s metrics.json, `topocover metrics --json`,
// `topocover khepera --json`) grouped by a field, each metric's median, quartiles and
// range per group as CSV, Markdown and LaTeX tables, a box plot per metric, the
// runs' coverage over time overlaid, and one HTML page with all of it.
#pragma once

#include "topocover/core/error.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace topocover::cli {

struct RunDocument {
  std::string source;  // the file
  nlohmann::json doc;  // a JSON object
};

// Each path is a JSON file, or a folder holding run.json or metrics.json (the first
// found). Errors name the path that is neither, or a file that is not a JSON object.
Result<std::vector<RunDocument>> LoadRunDocuments(const std::vector<std::string>& paths);

struct ComparisonOptions {
  // The field whose value names a run's group ("planner", "env", ...; a nested one
  // as "a.b"); a run without it is in the group "(none)".
  std::string group_by = "planner";
  // The metrics compared, by field ("time_to_coverage.90" for a nested one); a run
  // without one is left out of that metric's figures. Empty: every one of
  // kDefaultMetrics that some run has.
  std::vector<std::string> metrics;

  bool IsValid(std::string* error) const;
};

// C, L, L0, the path's length, productive and transit parts (in cells or mm), the
// overlap ratio, turns, rotation, strips, and the times to 50, 90 and 99% coverage.
extern const std::vector<std::string> kDefaultMetrics;

// One metric over one group: n runs that have it, its median, quartiles (medians of
// the lower and upper halves), least and greatest value.
struct GroupSummary {
  std::string group;
  std::string metric;
  std::size_t n = 0;
  double median = 0, q1 = 0, q3 = 0, min = 0, max = 0;
};

struct RunComparison {
  std::string group_by;
  std::vector<std::string> groups;      // in order of first appearance
  std::vector<std::string> metrics;     // compared
  std::vector<GroupSummary> summaries;  // per metric, per group (n > 0 only)
  // Every run's values (NaN where it has none), for the box plots.
  std::vector<std::string> run_group;
  std::vector<std::vector<double>> values;  // [metric][run]
  // Every run's coverage_curve ([t, C] pairs), empty where it has none.
  std::vector<std::vector<std::pair<double, double>>> curves;
  std::vector<std::string> sources;

  std::string Markdown() const;
  std::string Csv() const;
  std::string Latex() const;
};

RunComparison CompareRuns(const std::vector<RunDocument>& runs,
                          const ComparisonOptions& options);

// The runs' C(t) of each group that has some, summarised: at `samples` times evenly
// spaced from 0 to the group's longest run, the median and quartiles of its runs' C
// (each run's C held from one point of its curve to the next, its final C after its
// end).
struct CoverageBand {
  std::string group;
  std::size_t runs = 0;
  std::vector<double> t, median, q1, q3;
};
std::vector<CoverageBand> GroupCoverageBands(const RunComparison& comparison,
                                             std::size_t samples = 200);

// Up to this many runs with C(t), coverage_curves overlays every one; beyond, each
// group's median and quartiles.
inline constexpr std::size_t kMaxOverlaidCurves = 30;

// DIR/comparison.csv, .md, .tex, box_<metric>.png/.pdf (with their gnuplot scripts),
// coverage_curves.png/.pdf where runs have C(t) (kMaxOverlaidCurves), and comparison.html: the tables, the
// figures and C(t) by group (GroupCoverageBands) as an interactive chart, in one
// offline page.
Status WriteComparison(const RunComparison& comparison, const std::string& dir);

}  // namespace topocover::cli
