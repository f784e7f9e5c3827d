// Runs compared by a field: the per-group median, quartiles and range computed by
// hand for runs written here, nested fields and missing ones, the files written.
#include "run_comparison.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

RunDocument MadeRun(const std::string& planner, double c, std::optional<double> t90) {
  nlohmann::json j = {{"planner", planner}, {"C", c}};
  j["time_to_coverage"] = {{"90", t90 ? nlohmann::json(*t90) : nlohmann::json(nullptr)}};
  j["coverage_curve"] = {{0, 0.0}, {10, c}};
  return {planner + ".json", j};
}

const GroupSummary* Find(const RunComparison& c, const std::string& group,
                         const std::string& metric) {
  for (const GroupSummary& s : c.summaries) {
    if (s.group == group && s.metric == metric) return &s;
  }
  return nullptr;
}

TEST(RunComparison, MedianQuartilesAndRangePerGroup) {
  // Group a: C 0.5, 0.7, 0.9, 1.0: median 0.8; quartiles the medians of the halves,
  // 0.6 and 0.95. Group b: 1 to 5: median 3, quartiles 1.5 and 4.5.
  std::vector<RunDocument> runs = {MadeRun("a", 0.9, 30), MadeRun("a", 0.5, std::nullopt),
                                   MadeRun("a", 1.0, 20), MadeRun("a", 0.7, 40)};
  for (double v : {5.0, 1.0, 4.0, 2.0, 3.0}) runs.push_back(MadeRun("b", v, v));
  const RunComparison c = CompareRuns(runs, {});
  EXPECT_EQ(c.groups, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(c.metrics, (std::vector<std::string>{"C", "time_to_coverage.90"}));
  const GroupSummary* a = Find(c, "a", "C");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->n, 4u);
  EXPECT_DOUBLE_EQ(a->median, 0.8);
  EXPECT_DOUBLE_EQ(a->q1, 0.6);
  EXPECT_DOUBLE_EQ(a->q3, 0.95);
  EXPECT_DOUBLE_EQ(a->min, 0.5);
  EXPECT_DOUBLE_EQ(a->max, 1.0);
  const GroupSummary* b = Find(c, "b", "C");
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->median, 3);
  EXPECT_DOUBLE_EQ(b->q1, 1.5);
  EXPECT_DOUBLE_EQ(b->q3, 4.5);
  // A run that never reached 90% (null) is left out of that metric only.
  const GroupSummary* t = Find(c, "a", "time_to_coverage.90");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->n, 3u);
  EXPECT_DOUBLE_EQ(t->median, 30);
}

TEST(RunComparison, CoverageOverTimeByGroupHoldsEachRunsC) {
  // Three runs of group a, their C stepping up at hand-picked times; one of b.
  auto run = [](const std::string& g, std::vector<std::pair<double, double>> curve) {
    nlohmann::json j = {{"planner", g}, {"C", curve.back().second}};
    j["coverage_curve"] = curve;
    return RunDocument{g + ".json", j};
  };
  const std::vector<RunDocument> runs = {
      run("a", {{0, 0.0}, {4, 0.4}, {8, 0.8}}), run("a", {{0, 0.2}, {2, 0.6}, {10, 1.0}}),
      run("a", {{0, 0.1}, {5, 0.5}}), run("b", {{0, 0.3}, {1, 0.9}})};
  const std::vector<CoverageBand> bands = GroupCoverageBands(CompareRuns(runs, {}), 11);
  ASSERT_EQ(bands.size(), 2u);
  const CoverageBand& a = bands[0];
  EXPECT_EQ(a.group, "a");
  EXPECT_EQ(a.runs, 3u);
  ASSERT_EQ(a.t.size(), 11u);
  EXPECT_DOUBLE_EQ(a.t.back(), 10);  // the group's longest run
  // At t = 4: C 0.4, 0.6, 0.1 -> median 0.4, quartiles 0.1 and 0.6.
  EXPECT_DOUBLE_EQ(a.median[4], 0.4);
  EXPECT_DOUBLE_EQ(a.q1[4], 0.1);
  EXPECT_DOUBLE_EQ(a.q3[4], 0.6);
  // At t = 9, past the third run's end: 0.8, 0.6, 0.5 -> median 0.6.
  EXPECT_DOUBLE_EQ(a.median[9], 0.6);
  // At t = 10: 0.8, 1.0, 0.5.
  EXPECT_DOUBLE_EQ(a.median[10], 0.8);
  EXPECT_DOUBLE_EQ(bands[1].median[0], 0.3);
  EXPECT_DOUBLE_EQ(bands[1].median[10], 0.9);
}

TEST(RunComparison, AnyFieldGroupsARunWithoutItIsInNone) {
  std::vector<RunDocument> runs = {MadeRun("a", 1, 1), MadeRun("b", 1, 1)};
  runs[0].doc["arena"] = "two_rooms";
  ComparisonOptions o;
  o.group_by = "arena";
  o.metrics = {"C", "no_such_field"};
  const RunComparison c = CompareRuns(runs, o);
  EXPECT_EQ(c.groups, (std::vector<std::string>{"two_rooms", "(none)"}));
  EXPECT_EQ(c.metrics.size(), 2u);  // asked for: kept, with no summary
  EXPECT_FALSE(Find(c, "two_rooms", "no_such_field"));
}

TEST(RunComparison, TablesAndFiguresAreWritten) {
  const fs::path dir = fs::temp_directory_path() / "topocover_comparison";
  fs::remove_all(dir);
  std::vector<RunDocument> runs = {MadeRun("a", 0.5, 1), MadeRun("a", 0.7, 2),
                                   MadeRun("b", 0.9, 3)};
  const RunComparison c = CompareRuns(runs, {});
  const Status written = WriteComparison(c, dir.string());
  ASSERT_TRUE(written) << written.error().ToString();
  for (const char* f :
       {"comparison.csv", "comparison.md", "comparison.tex", "comparison.html",
        "box_C.png", "box_C.pdf", "box_C.gp", "coverage_curves.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  std::ifstream in(dir / "comparison.csv");
  std::stringstream csv;
  csv << in.rdbuf();
  EXPECT_NE(csv.str().find("\"a\",C,2,0.6,0.5,0.7,0.5,0.7\n"), std::string::npos)
      << csv.str();
  EXPECT_NE(c.Latex().find("C & a & 2 & 0.6 & 0.5 & 0.7 & 0.5 & 0.7 \\\\"),
            std::string::npos);
}

TEST(RunComparison, FoldersAndFilesAreReadOthersNamed) {
  const fs::path dir = fs::temp_directory_path() / "topocover_comparison_in";
  fs::remove_all(dir);
  fs::create_directories(dir / "sim");
  fs::create_directories(dir / "empty");
  std::ofstream(dir / "sim" / "run.json") << R"({"planner": "topological", "C": 1})";
  std::ofstream(dir / "metrics.json") << R"({"C": 0.9})";
  std::ofstream(dir / "list.json") << "[1, 2]";
  Result<std::vector<RunDocument>> ok =
      LoadRunDocuments({(dir / "sim").string(), (dir / "metrics.json").string()});
  ASSERT_TRUE(ok) << ok.error().ToString();
  EXPECT_EQ(ok->size(), 2u);
  EXPECT_EQ((*ok)[0].source, (dir / "sim" / "run.json").string());
  Result<std::vector<RunDocument>> empty = LoadRunDocuments({(dir / "empty").string()});
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().ToString().find("without run.json or metrics.json"),
            std::string::npos);
  Result<std::vector<RunDocument>> list =
      LoadRunDocuments({(dir / "list.json").string()});
  ASSERT_FALSE(list);
  EXPECT_NE(list.error().ToString().find("not a JSON object"), std::string::npos);
}

}  // namespace
}  // namespace topocover::cli
