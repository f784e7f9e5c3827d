// `topocover floor-oracle` end to end: its path read back by `topocover metrics`, and
// what a user can get wrong.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using topocover::testing::Topocover;

const fs::path kArenas = fs::path(TOPOCOVER_DATASETS_DIR) / "arenas";

TEST(FloorOracleCli, TheBestOfTheDirectionsTriedIsKeptAndItsPathReadsBack) {
  const fs::path dir = fs::temp_directory_path() / "topocover_floor_oracle_cli";
  fs::remove_all(dir);
  const std::string arena = (kArenas / "khepera_l_shape.env").string();
  const auto r = Topocover("floor-oracle --arena " + arena +
                               " --strip-angle-deg 0 90 --json --truth-out " +
                               (dir / "truth.csv").string() + " --out " + dir.string(),
                           false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["tried"].size(), 2u);
  for (const nlohmann::json& t : j["tried"]) {
    EXPECT_GT(t["C"].get<double>(), 0.9);
    EXPECT_LT(t["L"].get<double>(), 1.3);
    EXPECT_GT(t["strips"].get<int>(), 5);
    // The kept one is no worse in C than any tried that meets the goal as it does.
    if (t["meets_goal"] == j["meets_goal"]) {
      EXPECT_GE(j["C"].get<double>(), t["C"].get<double>());
    }
  }
  EXPECT_TRUE(fs::exists(dir / "path_composite.png"));
  // The truth CSV is the kept path: `metrics` finds the same C and L on it (floor-oracle
  // measures each direction without drawing its pictures, `metrics` draws them).
  const auto m = Topocover(
      "metrics --truth " + (dir / "truth.csv").string() + " --arena " + arena + " --json",
      false);
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const nlohmann::json k = nlohmann::json::parse(m.out);
  EXPECT_NEAR(k["C"].get<double>(), j["C"].get<double>(), 1e-4);
  EXPECT_NEAR(k["L"].get<double>(), j["L"].get<double>(), 1e-3);
}

TEST(FloorOracleCli, TheGoalRanksTheDirectionsBeforeCoverage) {
  // Strips along x and along y of the box and cylinder: one covers more, the other
  // drives less. With a goal both meet, the higher C is kept; with one whose L only the
  // shorter path meets, that one is kept whatever its C; each says whether it meets it.
  const std::string arena = (kArenas / "khepera_box_cylinder.env").string();
  const std::string base =
      "floor-oracle --arena " + arena + " --strip-angle-deg 0 90 --json";
  const auto all = Topocover(base + " --goal-coverage 0 --goal-l 100", false);
  ASSERT_EQ(all.exit_code, 0) << all.out;
  const nlohmann::json a = nlohmann::json::parse(all.out);
  EXPECT_EQ(a["goal"]["C"].get<double>(), 0.0);
  EXPECT_EQ(a["goal"]["L"].get<double>(), 100.0);
  const nlohmann::json &t0 = a["tried"][0], &t1 = a["tried"][1];
  EXPECT_TRUE(t0["meets_goal"].get<bool>() && t1["meets_goal"].get<bool>());
  EXPECT_EQ(a["C"].get<double>(), std::max(t0["C"].get<double>(), t1["C"].get<double>()));
  const double l0 = t0["L"].get<double>(), l1 = t1["L"].get<double>();
  ASSERT_GT(std::abs(l0 - l1), 0.01) << "the two directions' L must differ";
  const auto shorter = Topocover(
      base + " --goal-coverage 0 --goal-l " + std::to_string(0.5 * (l0 + l1)), false);
  ASSERT_EQ(shorter.exit_code, 0) << shorter.out;
  const nlohmann::json s = nlohmann::json::parse(shorter.out);
  EXPECT_DOUBLE_EQ(s["L"].get<double>(), std::min(l0, l1));
  EXPECT_TRUE(s["meets_goal"].get<bool>());
  EXPECT_NE(s["tried"][0]["meets_goal"].get<bool>(),
            s["tried"][1]["meets_goal"].get<bool>());
}

TEST(FloorOracleCli, ALargerBodyIsSweptAndMeasuredAsLarge) {
  // Its path, read back by `metrics` with the same body and strips, gives the same C
  // and L: the plan keeps a 70 mm body off the walls, and the sweep is 70 mm wide.
  const fs::path truth = fs::temp_directory_path() / "topocover_floor_oracle_70.csv";
  const std::string arena = (kArenas / "khepera_box_cylinder.env").string();
  const auto r =
      Topocover("floor-oracle --arena " + arena +
                    " --robot-diameter-mm 70 --json --truth-out " + truth.string(),
                false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto m = Topocover("metrics --truth " + truth.string() + " --arena " + arena +
                               " --robot-diameter-mm 70 --dx-mm 70 --json",
                           false);
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const nlohmann::json k = nlohmann::json::parse(m.out);
  EXPECT_NEAR(k["C"].get<double>(), j["C"].get<double>(), 1e-4);
  EXPECT_NEAR(k["L"].get<double>(), j["L"].get<double>(), 1e-3);
}

TEST(FloorOracleCli, BadInputIsNamed) {
  auto r = Topocover("floor-oracle --arena /nonexistent.env");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("/nonexistent.env"), std::string::npos) << r.out;
  const fs::path no_start = fs::temp_directory_path() / "topocover_oracle_no_start.env";
  { std::ofstream(no_start) << "units mm\nsize 600 600\n"; }
  r = Topocover("floor-oracle --arena " + no_start.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("no start pose"), std::string::npos) << r.out;
  const std::string arena = (kArenas / "khepera_l_shape.env").string();
  // Each flag a user can get wrong, and what the error then names.
  for (const auto& [flags, named] : {std::pair{"--gap-mm 300", "fits nowhere"},
                                     {"--contour-ratio 0.5", "--contour-ratio"},
                                     {"--goal-coverage 1.5", "--goal-coverage"},
                                     {"--goal-l 0", "--goal-l"}}) {
    r = Topocover("floor-oracle --arena " + arena + " " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags;
    EXPECT_NE(r.out.find(named), std::string::npos) << flags << ": " << r.out;
  }
}

}  // namespace
