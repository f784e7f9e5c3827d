// `topocover render` then `topocover track`, end to end: the heading from the mark,
// the overlay video, and the flags a user can get wrong.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using topocover::testing::Topocover;

const std::string kArena = std::string(TOPOCOVER_DATASETS_DIR) + "/overhead-arena";

class TrackCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / "topocover_track_cli";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    {
      std::ofstream truth(dir_ / "truth.csv");
      truth << "t_s,x_mm,y_mm,theta_rad\n";
      for (int k = 0; k <= 60; ++k) truth << k / 15.0 << ',' << -100 + 3 * k << ",0,0\n";
    }
    auto r = Topocover("calibrate floor --points " + kArena +
                       "/calibrationPoints.xml --out " + (dir_ / "floor.yml").string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    r = Topocover("render --truth " + (dir_ / "truth.csv").string() + " --floor " +
                  (dir_ / "floor.yml").string() + " --background " + kArena +
                  "/background.png --out " + (dir_ / "run.avi").string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }
  std::string Track(const std::string& extra) const {
    return "track " + (dir_ / "run.avi").string() + " --floor " +
           (dir_ / "floor.yml").string() + " --out " + (dir_ / "out").string() + " " +
           extra;
  }
  static fs::path dir_;
};
fs::path TrackCli::dir_;

TEST_F(TrackCli, TheMarkGivesAHeadingInPathCsvAndTheOverlayVideoIsWritten) {
  const auto r = Topocover(Track("--mark bright --overlay-video " +
                                 (dir_ / "overlay.avi").string() + " --json"),
                           false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["headings"], j["tracked"]);
  EXPECT_GT(j["tracked"].get<int>(), 50);
  EXPECT_GT(fs::file_size(dir_ / "overlay.avi"), 10000u);
  std::ifstream csv(dir_ / "out" / "path.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "frame,t_s,u_px,v_px,confidence,lost,x_mm,y_mm,heading_rad,sigma_px");
  std::getline(csv, row);
  // The columns by name.
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
    return out;
  };
  const std::vector<std::string> names = split(header), cells = split(row);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(names.begin(), names.end(), name);
    return cells.at(static_cast<std::size_t>(at - names.begin()));
  };
  EXPECT_NEAR(std::stod(column("heading_rad")), 0.0, 0.15);  // the truth faces +x
  const double sigma = std::stod(column("sigma_px"));
  EXPECT_GT(sigma, 0.0);  // the fit's standard error: small, not zero
  EXPECT_LT(sigma, 0.2);
}

TEST_F(TrackCli, BadFlagsAreNamed) {
  auto r = Topocover(Track("--mark purple"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--mark: expected bright, dark or none, got 'purple'"),
            std::string::npos)
      << r.out;
  r = Topocover(Track("--smooth 4"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--smooth"), std::string::npos) << r.out;
  r = Topocover(Track("--mark dark --mark-offset 1.5"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--mark-offset"), std::string::npos) << r.out;
  r = Topocover(Track("--overlay-video /nonexistent/dir/o.avi"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("overlay video"), std::string::npos) << r.out;
  // A robot larger than the frame: refused before any work, not an abort.
  r = Topocover(Track("--robot-diameter-mm 20000"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("image radius"), std::string::npos) << r.out;
  r = Topocover(Track("--radius-px 1e9"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--radius-px"), std::string::npos) << r.out;
}

}  // namespace
