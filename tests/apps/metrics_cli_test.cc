// `topocover metrics` end to end.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using topocover::testing::Topocover;

TEST(MetricsCli, AZigzagTruthOverASquareArena) {
  const fs::path dir = fs::temp_directory_path() / "topocover_metrics_cli";
  fs::create_directories(dir);
  {
    std::ofstream env(dir / "arena.env");
    env << "units mm\nsize 440 440\norigin -220 -220\n";
    std::ofstream truth(dir / "truth.csv");
    truth << "t_s,x_mm,y_mm,theta_rad\n";
    double t = 0;
    for (int s = 0; s < 8; ++s) {  // 8 strips 55 mm apart, the whole square
      const double x = -220 + 27.5 + 2 + s * 55.0;
      for (int k = 0; k <= 190; ++k) {
        const double y = s % 2 == 0 ? -190.5 + 2 * k : 189.5 - 2 * k;
        truth << (t += 0.05) << ',' << x << ',' << y << ",0\n";
      }
    }
  }
  const auto r = Topocover("metrics --truth " + (dir / "truth.csv").string() +
                               " --arena " + (dir / "arena.env").string() +
                               " --dx-mm 55 --json --out " + dir.string(),
                           false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"C", "L", "L0", "path_length_mm", "minimal_path_mm"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j["C"].get<double>(), 0.95);
  EXPECT_NEAR(j["L"].get<double>(), 1.0, 0.1);
  // The uncovered floor by distance from the walls adds up to all of it; strips ending
  // 2 to 3 mm short of the walls leave most of it within 5 mm of them.
  double uncovered = 0;
  for (const auto& band : j["uncovered_by_wall_distance"])
    uncovered += band["area_mm2"].get<double>();
  const double all = j["coverable_mm2"].get<double>() - j["covered_mm2"].get<double>();
  EXPECT_NEAR(uncovered, all, 1e-6 * j["coverable_mm2"].get<double>());
  EXPECT_GT(j["uncovered_by_wall_distance"][0]["area_mm2"].get<double>(), 0.5 * all);
  EXPECT_TRUE(j["uncovered_by_wall_distance"].back()["to_mm"].is_null());
  EXPECT_TRUE(fs::exists(dir / "path_composite.png"));
  EXPECT_TRUE(fs::exists(dir / "heat_map.png"));
  // A zigzag of touching strips: all but the joins' overlap productive, C(t) ending at
  // C and growing with time (the strips are driven at one speed).
  EXPECT_NEAR(j["productive_path_mm"].get<double>() + j["transit_path_mm"].get<double>(),
              j["path_length_mm"].get<double>(),
              1e-6 * j["path_length_mm"].get<double>());
  EXPECT_GT(j["productive_path_mm"].get<double>(),
            0.95 * j["path_length_mm"].get<double>());
  EXPECT_LT(j["overlap_ratio"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(j["coverage_curve"].back()[1].get<double>(), j["C"].get<double>());
  const double t50 = j["time_to_final_coverage"]["50"],
               t99 = j["time_to_final_coverage"]["99"];
  EXPECT_NEAR(t50 / t99, 0.5, 0.05);
}

TEST(MetricsCli, BadInputIsNamed) {
  auto r = Topocover("metrics --truth /nonexistent.csv --arena /nonexistent.env");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("/nonexistent.env"), std::string::npos);
  const fs::path cells = fs::temp_directory_path() / "topocover_metrics_cells.env";
  { std::ofstream(cells) << "size 20 20\n"; }
  r = Topocover("metrics --truth /nonexistent.csv --arena " + cells.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("units mm"), std::string::npos);
}

// The regression trials' truths and logs (datasets/trials).
const fs::path kTrials = fs::path(TOPOCOVER_DATASETS_DIR) / "trials";
const fs::path kArenas = fs::path(TOPOCOVER_DATASETS_DIR) / "arenas";

TEST(MetricsCli, TheLogGivesTheEncoderPathBesideTheFloorPath) {
  const auto r = Topocover(
      "metrics --truth " + (kTrials / "box_cylinder/truth.csv").string() + " --log " +
          (kTrials / "box_cylinder/trial.jsonl").string() + " --arena " +
          (kArenas / "khepera_box_cylinder.env").string() + " --json",
      false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["path_source"], "encoders");
  EXPECT_NEAR(j["path_difference_mm"].get<double>(), 0.0,
              0.01 * j["floor_path_mm"].get<double>());
}

TEST(MetricsCli, ACompositeImageGivesC) {
  const fs::path dir = fs::temp_directory_path() / "topocover_metrics_composite";
  fs::remove_all(dir);
  const std::string arena = (kArenas / "khepera_box_cylinder.env").string();
  auto r = Topocover("metrics --truth " + (kTrials / "box_cylinder/truth.csv").string() +
                         " --arena " + arena + " --out " + dir.string() + " --json",
                     false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const double c_truth = nlohmann::json::parse(r.out)["C"];
  r = Topocover("metrics --composite " + (dir / "path_composite.png").string() +
                    " --log " + (kTrials / "box_cylinder/trial.jsonl").string() +
                    " --arena " + arena + " --json",
                false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["coverage_source"], "composite");
  EXPECT_NEAR(j["C"].get<double>(), c_truth, 0.002);
  // The regression trials' logs are reduced to their start, state and end records:
  // without the sensor samples' odometry the log cannot be checked against the
  // composite, and says so (a full log is: apps/khepera_cli, TheEmbeddedArena).
  EXPECT_EQ(j["log_check"], "not checked: the log has no odometry");
  // A composite of another size is named.
  r = Topocover("metrics --composite " + (dir / "path_composite.png").string() +
                " --log " + (kTrials / "box_cylinder/trial.jsonl").string() +
                " --arena " + arena + " --mm-per-px 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("the composite is"), std::string::npos) << r.out;
}

TEST(MetricsCli, ALogFromAnotherRunIsRefused) {
  const auto r =
      Topocover("metrics --truth " + (kTrials / "box_cylinder/truth.csv").string() +
                " --log " + (kTrials / "l_shape/trial.jsonl").string() + " --arena " +
                (kArenas / "khepera_box_cylinder.env").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("from another run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("l_shape/trial.jsonl"), std::string::npos) << r.out;
}

TEST(MetricsCli, ABadLogNamesItsLine) {
  const fs::path log = fs::temp_directory_path() / "topocover_metrics_bad.jsonl";
  { std::ofstream(log) << "{\"type\":\"start\"}\nnot json\n"; }
  auto r = Topocover("metrics --truth " + (kTrials / "box_cylinder/truth.csv").string() +
                     " --log " + log.string() + " --arena " +
                     (kArenas / "khepera_box_cylinder.env").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find(log.string() + ":2"), std::string::npos) << r.out;
  { std::ofstream(log) << ""; }
  r = Topocover("metrics --truth " + (kTrials / "box_cylinder/truth.csv").string() +
                " --log " + log.string() + " --arena " +
                (kArenas / "khepera_box_cylinder.env").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("empty"), std::string::npos) << r.out;
  r = Topocover("metrics --log " + log.string() + " --arena " +
                (kArenas / "khepera_box_cylinder.env").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--composite"), std::string::npos) << r.out;
}

TEST(MetricsCli, CsvColumnsAreReadByName) {
  // The same truth with its columns reordered and two more: the same C; without
  // y_mm, an error naming the column.
  const fs::path dir = fs::temp_directory_path() / "topocover_metrics_cli_columns";
  fs::create_directories(dir);
  {
    std::ofstream env(dir / "arena.env");
    env << "units mm\nsize 440 440\norigin -220 -220\n";
    std::ofstream a(dir / "a.csv"), b(dir / "b.csv"), c(dir / "c.csv"), d(dir / "d.csv");
    a << "t_s,x_mm,y_mm,theta_rad\n";
    b << "frame,t_s,y_mm,x_mm,quality\n";
    c << "t_s,x_mm\n";
    d << "t_s,x_mm,y_mm\n0,1,2\n1,12abc,3\n";
    for (int k = 0; k <= 100; ++k) {
      const double x = -150 + 3 * k, y = 20.0 * std::sin(0.1 * k);
      a << k << ',' << x << ',' << y << ",0\n";
      b << k << ',' << k << ',' << y << ',' << x << ",0.9\n";
      c << k << ',' << x << '\n';
    }
  }
  const std::string arena = " --arena " + (dir / "arena.env").string() + " --json";
  const auto ra = Topocover("metrics --truth " + (dir / "a.csv").string() + arena, false);
  const auto rb = Topocover("metrics --truth " + (dir / "b.csv").string() + arena, false);
  ASSERT_EQ(ra.exit_code, 0) << ra.out;
  ASSERT_EQ(rb.exit_code, 0) << rb.out;
  EXPECT_EQ(nlohmann::json::parse(ra.out)["C"], nlohmann::json::parse(rb.out)["C"]);
  const auto rc = Topocover("metrics --truth " + (dir / "c.csv").string() + arena);
  EXPECT_EQ(rc.exit_code, 2);
  EXPECT_NE(rc.out.find("'y_mm'"), std::string::npos) << rc.out;
  EXPECT_NE(rc.out.find("c.csv"), std::string::npos) << rc.out;
  const auto rd = Topocover("metrics --truth " + (dir / "d.csv").string() + arena);
  EXPECT_EQ(rd.exit_code, 2);
  EXPECT_NE(rd.out.find("d.csv:3"), std::string::npos) << rd.out;
  EXPECT_NE(rd.out.find("'12abc'"), std::string::npos) << rd.out;
}

}  // namespace
