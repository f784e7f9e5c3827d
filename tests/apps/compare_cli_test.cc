// topocover compare RESULT...: runs made by the simulator compared by planner; the page
// shows the runs' own numbers; a path that is not a result is named.
#include "cli_runner.h"
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using topocover::testing::CliRun;
using topocover::testing::Topocover;

std::string Text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CompareCli, SimulatorRunsComparedByPlanner) {
  const fs::path dir = fs::temp_directory_path() / "topocover_compare_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string envs = std::string(TOPOCOVER_DATASETS_DIR) + "/environments/";
  double l_topological = 0;
  for (const char* planner : {"topological", "boustrophedon-oracle"}) {
    const CliRun r = Topocover(
        "sim --env " + envs + "maze.env --planner " + planner + " --json", false);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ofstream(dir / (std::string(planner) + ".json")) << r.out;
    if (std::string(planner) == "topological")
      l_topological = nlohmann::json::parse(r.out)["L"].get<double>();
  }
  // One run a group: its median, quartiles and range are its own value.
  const CliRun r = Topocover("compare " + (dir / "topological.json").string() + " " +
                             (dir / "boustrophedon-oracle.json").string() + " --out " +
                             (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string csv = Text(dir / "out" / "comparison.csv");
  const std::string v = fmt::format("{:.9g}", l_topological);
  EXPECT_NE(csv.find("\"topological\",L,1," + v + "," + v + "," + v + "," + v + "," + v),
            std::string::npos)
      << csv;
  const std::string html = Text(dir / "out" / "comparison.html");
  EXPECT_NE(html.find(fmt::format("{:.4g}", l_topological)), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "box_L.pdf"));
}

TEST(CompareCli, TheSweepsRunsAreResultsToCompare) {
  const fs::path dir = fs::temp_directory_path() / "topocover_compare_sweep";
  fs::remove_all(dir);
  const std::string datasets = TOPOCOVER_DATASETS_DIR;
  CliRun r =
      Topocover("compare --datasets " + datasets + " --random 3 --no-floorplans --runs " +
                (dir / "runs").string() + " --out " + (dir / "sweep").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json one =
      nlohmann::json::parse(Text(dir / "runs" / "random-random-1-topological.json"));
  EXPECT_EQ(one["group"], "random");
  EXPECT_EQ(one["planner"], "topological");
  // The three random worlds' topological runs, grouped by planner: n 3 each.
  r = Topocover("compare " +
                (dir / "runs" / "random-random-1-topological.json").string() + " " +
                (dir / "runs" / "random-random-2-topological.json").string() + " " +
                (dir / "runs" / "random-random-3-topological.json").string() + " " +
                (dir / "runs" / "random-random-1-boustrophedon-oracle.json").string() +
                " --out " + (dir / "compared").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(
      Text(dir / "compared" / "comparison.csv").find("\"topological\",C,3,1,1,1,1,1"),
      std::string::npos);
}

TEST(CompareCli, APathThatIsNoResultIsNamed) {
  const CliRun r = Topocover("compare /nonexistent/run.json --out /tmp/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("/nonexistent/run.json"), std::string::npos) << r.out;
  const fs::path one = fs::temp_directory_path() / "topocover_compare_one.json";
  std::ofstream(one) << R"({"planner": "topological", "C": 1})";
  const CliRun g = Topocover("compare " + one.string() + " --group-by '' --out /tmp/x");
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_NE(g.out.find("--group-by"), std::string::npos) << g.out;
  const CliRun m =
      Topocover("compare " + one.string() + " --metric Cx --out " +
                (fs::temp_directory_path() / "topocover_compare_one").string());
  EXPECT_EQ(m.exit_code, 0) << m.out;
  EXPECT_NE(m.out.find("--metric Cx: no run has it"), std::string::npos) << m.out;
}

}  // namespace
