// `topocover render` then `topocover evaluate`, end to end.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using topocover::testing::Topocover;

const std::string kArena = std::string(TOPOCOVER_DATASETS_DIR) + "/overhead-arena";

TEST(EvaluateCli, RendersATrialAndEvaluatesIt) {
  const fs::path dir = fs::temp_directory_path() / "topocover_evaluate_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream truth(dir / "truth.csv");
    truth << "t_s,x_mm,y_mm,theta_rad\n";
    double t = 0;
    for (int s = 0; s < 4; ++s) {  // 4 strips of 300 mm, 55 mm apart
      const double x = -110 + s * 55.0;
      for (int k = 0; k <= 150; ++k) {
        truth << (t += 1.0 / 15) << ',' << x << ','
              << (s % 2 == 0 ? -150 + 2 * k : 150 - 2 * k) << ",0\n";
      }
    }
    std::ofstream env(dir / "arena.env");
    env << "units mm\nsize 330 420\norigin -165 -210\n";
    std::ofstream far(dir / "far.env");
    far << "units mm\nsize 300 300\norigin 2000 2000\n";
  }
  auto r = Topocover("calibrate floor --points " + kArena +
                     "/calibrationPoints.xml --out " + (dir / "floor.yml").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = Topocover("render --truth " + (dir / "truth.csv").string() + " --floor " +
                (dir / "floor.yml").string() + " --background " + kArena +
                "/background.png --out " + (dir / "run.avi").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = Topocover("evaluate " + (dir / "run.avi").string() + " --floor " +
                    (dir / "floor.yml").string() + " --arena " +
                    (dir / "arena.env").string() + " --out " + (dir / "ev").string() +
                    " --json",
                false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"C", "L", "L0", "path_length_mm", "minimal_path_mm", "composites"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // 4 strips of 300 mm over an arena of 6 strips of 420 mm (less the walls).
  EXPECT_GT(j["C"].get<double>(), 0.45);
  EXPECT_LT(j["C"].get<double>(), 0.75);
  EXPECT_GT(j["composites"]["iou"].get<double>(), 0.8);
  // Over the course of the trial: the path is productive and transit; C(t) ends at the
  // raster's C, within a point of the exact one; a zigzag of 4 strips repeats little.
  EXPECT_NEAR(j["productive_path_mm"].get<double>() + j["transit_path_mm"].get<double>(),
              j["path_length_mm"].get<double>(),
              1e-6 * j["path_length_mm"].get<double>());
  ASSERT_FALSE(j["coverage_curve"].empty());
  EXPECT_NEAR(j["coverage_curve"].back()[1].get<double>(), j["C"].get<double>(), 0.01);
  EXPECT_LT(j["overlap_ratio"].get<double>(), 0.2);
  EXPECT_TRUE(j["time_to_final_coverage"]["90"].is_number());
  // The intervals hold their estimates.
  ASSERT_TRUE(j["C_interval"].is_array());
  EXPECT_LE(j["C_interval"][0].get<double>(), j["C"].get<double>());
  EXPECT_GE(j["C_interval"][1].get<double>(), j["C"].get<double>());
  if (j["L"].is_number() && j["L_interval"].is_array()) {
    EXPECT_LE(j["L_interval"][0].get<double>(), j["L"].get<double>());
    EXPECT_GE(j["L_interval"][1].get<double>(), j["L"].get<double>());
  }
  EXPECT_NEAR(j["path_length_mm"].get<double>(), 4 * 300 + 3 * 55, 0.05 * 1365);
  for (const char* f :
       {"report.html", "metrics.json", "path_composite.png", "appearance_composite.png",
        "disagreement.png", "heat_map.png", "path.csv"}) {
    EXPECT_TRUE(fs::exists(dir / "ev" / f)) << f;
  }
  // A video whose name is not UTF-8 (Latin-1 "café.avi"): metrics.json is written, the
  // byte that JSON cannot carry shown as U+FFFD (writing it used to throw).
  const fs::path latin1 = dir / "caf\xE9.avi";
  fs::copy_file(dir / "run.avi", latin1);
  r = Topocover("evaluate '" + latin1.string() + "' --floor " + (dir / "floor.yml").string() +
                    " --arena " + (dir / "arena.env").string() + " --out " +
                    (dir / "ev_latin1").string(),
                false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  {
    std::ifstream in(dir / "ev_latin1" / "metrics.json");
    const nlohmann::json m = nlohmann::json::parse(in);
    EXPECT_EQ(m["inputs"]["video"], (dir / "caf\xEF\xBF\xBD.avi").string());
    EXPECT_DOUBLE_EQ(m["C"].get<double>(), j["C"].get<double>());
  }
  // An arena placed out of the camera's view is refused, saying how much.
  r = Topocover("evaluate " + (dir / "run.avi").string() + " --floor " +
                (dir / "floor.yml").string() + " --arena " + (dir / "far.env").string() +
                " --out " + (dir / "ev2").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("outside the camera's view"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(100.00%)"), std::string::npos) << r.out;
  // A video in which the robot is never seen (it drives 5 m away) is an error, not C 0.
  {
    std::ofstream away(dir / "away.csv");
    away << "t_s,x_mm,y_mm,theta_rad\n0,5000,5000,0\n3,5100,5000,0\n";
  }
  r = Topocover("render --truth " + (dir / "away.csv").string() + " --floor " +
                (dir / "floor.yml").string() + " --background " + kArena +
                "/background.png --out " + (dir / "away.avi").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = Topocover("evaluate " + (dir / "away.avi").string() + " --floor " +
                (dir / "floor.yml").string() + " --arena " +
                (dir / "arena.env").string() + " --out " + (dir / "ev4").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("not found in any of its"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "ev4" / "path.csv"));
  // An arena larger than the view: refused, or with --visible-only measured in view.
  {
    std::ofstream big(dir / "big.env");
    big << "units mm\nsize 1400 1400\norigin -700 -700\n";
  }
  const std::string big = " --floor " + (dir / "floor.yml").string() + " --arena " +
                          (dir / "big.env").string() + " --out " + (dir / "ev3").string();
  r = Topocover("evaluate " + (dir / "run.avi").string() + big);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("mm^2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--visible-only"), std::string::npos) << r.out;
  r = Topocover("evaluate " + (dir / "run.avi").string() + big + " --visible-only --json",
                false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json v = nlohmann::json::parse(r.out);
  EXPECT_TRUE(v["visible_only"].get<bool>());
  EXPECT_GT(v["coverable_unseen_fraction"].get<double>(), 0.1);
  EXPECT_LT(v["coverable_unseen_fraction"].get<double>(), 0.9);
  EXPECT_GT(v["C"].get<double>(), 0.0);
}

}  // namespace
