// `topocover sim` end to end: the binary is run as a user would run it.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using topocover::testing::CliRun;
using topocover::testing::Topocover;

std::string Dataset(const std::string& rel) {
  return (fs::path(TOPOCOVER_DATASETS_DIR) / rel).string();
}

TEST(SimCli, DefaultRunPrintsATable) {
  const CliRun r = Topocover("sim");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("embedded:default"), std::string::npos);
  EXPECT_NE(r.out.find("cells reachable"), std::string::npos);
  EXPECT_NE(r.out.find("L0 = Pa/Pm"), std::string::npos);
}

TEST(SimCli, JsonHasTheDocumentedKeysAndTheyAreConsistent) {
  const CliRun r =
      Topocover("sim --json --planner random-bounce --seed 5 --max-steps 4000");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"env", "planner", "seed", "cells_reachable", "covered",
                          "visits", "C", "path_length", "minimal_path_length", "L0", "L",
                          "steps", "turns", "bumps", "finished"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const auto& v = j["visits"];
  EXPECT_EQ(j["covered"].get<long long>() + v["never"].get<long long>(),
            j["cells_reachable"].get<long long>());
  EXPECT_EQ(v["once"].get<long long>() + v["twice"].get<long long>() +
                v["more"].get<long long>(),
            j["covered"].get<long long>());
  EXPECT_DOUBLE_EQ(j["C"].get<double>(),
                   j["covered"].get<double>() / j["cells_reachable"].get<double>());
  EXPECT_DOUBLE_EQ(j["minimal_path_length"].get<double>(),
                   j["cells_reachable"].get<double>() - 1);
  // Over the course of the run, against the simulator's own visit counts: the path is
  // productive and transit; the overlap is the cells visited more than once; C(t)
  // ends at C, and random bounce repeats itself.
  EXPECT_DOUBLE_EQ(j["productive_path"].get<double>() + j["transit_path"].get<double>(),
                   j["path_length"].get<double>());
  EXPECT_DOUBLE_EQ(j["productive_path"].get<double>(), j["covered"].get<double>() - 1);
  EXPECT_DOUBLE_EQ(
      j["overlap_ratio"].get<double>(),
      (v["twice"].get<double>() + v["more"].get<double>()) / j["covered"].get<double>());
  ASSERT_FALSE(j["coverage_curve"].empty());
  EXPECT_DOUBLE_EQ(j["coverage_curve"].back()[1].get<double>(), j["C"].get<double>());
  EXPECT_GT(j["transit_path"].get<double>(), 0.0);
  for (const char* m : {"50", "90", "95", "99"}) {
    EXPECT_TRUE(j["time_to_coverage"].contains(m)) << m;
    EXPECT_TRUE(j["time_to_final_coverage"][m].is_number()) << m;
  }
  EXPECT_DOUBLE_EQ(j["L0"].get<double>(), j["path_length"].get<double>() /
                                              j["minimal_path_length"].get<double>());
  EXPECT_EQ(j["steps"].get<long long>(), 4000);
  EXPECT_EQ(j["seed"].get<long long>(), 5);
  EXPECT_EQ(j["env"], "embedded:default");
}

TEST(SimCli, AnEmptyRoomsBoustrophedonHasAStripPerColumn) {
  // 46 x 46 reachable cells: 46 columns, each a strip of 45 moves, joined by steps of
  // one cell (two 90 degree turns each).
  const CliRun r =
      Topocover("sim --json --planner boustrophedon-oracle --env " +
                std::string(TOPOCOVER_DATASETS_DIR) + "/environments/empty_room.env");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["cells_reachable"], 46 * 46);
  EXPECT_EQ(j["strips"], 46);
  EXPECT_EQ(j["turns"], 2 * 45);
}

TEST(SimCli, OutWritesWorldPngAndRunJson) {
  const fs::path dir = fs::temp_directory_path() / "topocover_sim_cli_out";
  fs::remove_all(dir);
  const CliRun r =
      Topocover("sim --planner random-bounce --max-steps 500 --env " +
                Dataset("environments/circles.env") + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ASSERT_TRUE(fs::exists(dir / "world.png"));
  std::ifstream in(dir / "run.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["path"].size(), j["path_length"].get<std::size_t>() + 1);
  EXPECT_EQ(j["trace"].size(), 501u);
  EXPECT_EQ(j["trace"][0]["step"], 0);
}

TEST(SimCli, FloorPlansLoadFromImages) {
  const CliRun r = Topocover("sim --json --planner random-bounce --max-steps 100 --map " +
                             Dataset("floorplans/lab_ipa.png") + " --cell-size 0.3");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["grid"]["width"], 144);
}

TEST(SimCli, BadInputExitsTwoWithTheProblemNamed) {
  const fs::path bad = fs::temp_directory_path() / "topocover_cli_bad.env";
  {
    std::ofstream out(bad);
    out << "size 20 20\ncircle 5 5\n";
  }
  CliRun r = Topocover("sim --env " + bad.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find(bad.string() + ":2:"), std::string::npos) << r.out;
  r = Topocover("sim --env /nonexistent.env");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("/nonexistent.env"), std::string::npos);
  r = Topocover("sim --planner teleport");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("teleport"), std::string::npos);
  r = Topocover("sim --seed minus-one");
  EXPECT_EQ(r.exit_code, 2);
  r = Topocover("sim --sensor-range 0");
  EXPECT_EQ(r.exit_code, 2);
  r = Topocover("sim --max-steps -5");
  EXPECT_EQ(r.exit_code, 2);
  // A budget near 2^62 would overflow the planner-call budget; -1 is not a seed (it
  // would wrap round to 2^64 - 1).
  r = Topocover("sim --max-steps 4611686018427387904");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--max-steps"), std::string::npos) << r.out;
  r = Topocover("sim --seed -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("a seed is a whole number"), std::string::npos) << r.out;
  r = Topocover("sim --env a.env --map b.png");
  EXPECT_EQ(r.exit_code, 2);
  r = Topocover("sim --map /nonexistent.png");
  EXPECT_EQ(r.exit_code, 2);
  r = Topocover("");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(SimCli, HelpListsEveryFlag) {
  const CliRun top = Topocover("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("sim"), std::string::npos);
  const CliRun sim = Topocover("sim --help");
  EXPECT_EQ(sim.exit_code, 0);
  for (const char* flag :
       {"--env", "--map", "--resolution", "--cell-size", "--planner", "--seed",
        "--sensor-range", "--max-steps", "--out", "--json"}) {
    EXPECT_NE(sim.out.find(flag), std::string::npos) << flag;
  }
}

TEST(SimCli, UnwritableOutputIsAFailureNotACrash) {
  const CliRun r = Topocover(
      "sim --planner random-bounce --max-steps 10 --out "
      "/proc/topocover_cannot_write_here");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("cells reachable"),
            std::string::npos);  // results were printed first
}

}  // namespace
