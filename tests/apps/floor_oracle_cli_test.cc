// `topocover floor-oracle` end to end: its path read back by `topocover metrics`, and
// what a user can get wrong.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
    // The kept one is no worse in C than any tried (neither meets C >= 0.95 with
    // L <= 1.2 ahead of the other here unless both do).
    if (j["C"].get<double>() < 0.95 || j["L"].get<double>() > 1.2) {
      EXPECT_GE(j["C"].get<double>(), t["C"].get<double>());
    }
  }
  EXPECT_TRUE(fs::exists(dir / "path_composite.png"));
  // The truth CSV is the kept path: `metrics` finds the same C and L on it.
  const auto m = Topocover(
      "metrics --truth " + (dir / "truth.csv").string() + " --arena " + arena + " --json",
      false);
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const nlohmann::json k = nlohmann::json::parse(m.out);
  EXPECT_NEAR(k["C"].get<double>(), j["C"].get<double>(), 1e-4);
  EXPECT_NEAR(k["L"].get<double>(), j["L"].get<double>(), 1e-3);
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
  r = Topocover("floor-oracle --arena " + arena + " --gap-mm 300");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("fits nowhere"), std::string::npos) << r.out;
  r = Topocover("floor-oracle --arena " + arena + " --contour-ratio 0.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--contour-ratio"), std::string::npos) << r.out;
}

}  // namespace
