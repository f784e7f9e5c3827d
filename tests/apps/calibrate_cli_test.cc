// `topocover calibrate` end to end.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

using topocover::testing::CliRun;
using topocover::testing::Topocover;

const std::string kArena = std::string(TOPOCOVER_DATASETS_DIR) + "/overhead-arena";
const std::string kLeft = "'/usr/share/doc/opencv-doc/examples/data/left*.jpg'";

TEST(CalibrateCli, IntrinsicsJsonAndYaml) {
  const fs::path yml = fs::temp_directory_path() / "topocover_cli_camera.yml";
  const CliRun r =
      Topocover("calibrate intrinsics --images " + kLeft +
                    " --board 9x6 --square-mm 25 --json --out " + yml.string(),
                false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"views_used", "rms_px", "per_view_rms_px", "fx", "fy", "cx",
                          "cy", "distortion", "sigma"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["views_used"], 13);  // left.jpg (no full board) is skipped
  EXPECT_NEAR(j["rms_px"].get<double>(), 0.408, 0.005);
  EXPECT_EQ(j["outlier_views"].size(), 1u);
  EXPECT_TRUE(fs::exists(yml));
}

TEST(CalibrateCli, FloorJsonAndCheckImage) {
  const fs::path check = fs::temp_directory_path() / "topocover_cli_check.png";
  const CliRun r =
      Topocover("calibrate floor --points " + kArena + "/calibrationPoints.xml --image " +
                    kArena + "/calibration.png --check " + check.string() + " --json",
                false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"points", "mean_error_mm", "max_error_mm", "loo_mean_error_mm"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["points"], 69);
  EXPECT_LT(j["mean_error_mm"].get<double>(), 1.0);
  EXPECT_TRUE(fs::exists(check));
}

TEST(CalibrateCli, BadInputIsAClearErrorAndANonZeroExit) {
  CliRun r = Topocover("calibrate intrinsics --images '/nonexistent/*.jpg'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("no file matches"), std::string::npos);
  r = Topocover(
      "calibrate intrinsics --images "
      "'/usr/share/doc/opencv-doc/examples/data/smarties.png'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("no 9x6 board"), std::string::npos);
  EXPECT_NE(r.out.find("at least 3"), std::string::npos);
  r = Topocover("calibrate intrinsics --images " + kLeft + " --board 9by6");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--board"), std::string::npos);
  const fs::path few = fs::temp_directory_path() / "topocover_cli_few.csv";
  {
    std::ofstream out(few);
    out << "x_mm,y_mm,u_px,v_px\n0,0,1,1\n1,0,2,1\n0,1,1,2\n";
  }
  r = Topocover("calibrate floor --points " + few.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("at least 4"), std::string::npos);
  const fs::path bad_yml = fs::temp_directory_path() / "topocover_cli_bad.yml";
  {
    std::ofstream out(bad_yml);
    out << "%YAML:1.0\n---\nimage_width: 640\n";
  }
  r = Topocover("calibrate floor --points " + kArena +
                "/calibrationPoints.xml --camera " + bad_yml.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find(bad_yml.string()), std::string::npos);
  r = Topocover("calibrate floor --points /nonexistent.xml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("/nonexistent.xml"), std::string::npos);
  // Images of one pixel, and squares of 1e300 mm: errors, not aborts.
  const fs::path tiny = fs::temp_directory_path() / "topocover_cli_tiny";
  fs::create_directories(tiny);
  // A 1 x 1 grey PNG.
  const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00,
      0x00, 0x3a, 0x7e, 0x9b, 0x55, 0x00, 0x00, 0x00, 0x0a, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x68, 0x00, 0x00, 0x00, 0x82, 0x00, 0x81, 0x77, 0xcd, 0x72, 0xb6, 0x00,
      0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  for (const char* name : {"a.png", "b.png", "c.png"}) {
    std::ofstream out(tiny / name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(png), sizeof png);
  }
  r = Topocover("calibrate intrinsics --images '" + (tiny / "*.png").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("too small for a 9x6 board"), std::string::npos) << r.out;
  r = Topocover("calibrate intrinsics --images " + kLeft + " --square-mm 1e300");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("square size"), std::string::npos) << r.out;
}

}  // namespace
