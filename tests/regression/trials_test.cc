// The regression trials of datasets/trials/: each trial's overhead video is rendered
// from its committed truth through the real overhead-arena camera, evaluated with
// its trial log, and its C and L must stay within the manifest's tolerances of the
// expected numbers, and within the accuracy goals (C 0.5 points, L 2%) of the
// truth's. `scripts/make-trials.sh` regenerates the numbers when a change is meant.
#include "../apps/cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using topocover::testing::Topocover;

const fs::path kRoot = fs::path(TOPOCOVER_DATASETS_DIR).parent_path();

nlohmann::json Manifest() {
  std::ifstream in(kRoot / "datasets" / "trials" / "manifest.json");
  return nlohmann::json::parse(in);
}

class Trial : public ::testing::TestWithParam<std::string> {};

TEST_P(Trial, TheVideoGivesTheExpectedCAndL) {
  nlohmann::json trial;
  const nlohmann::json manifest = Manifest();
  for (const nlohmann::json& t : manifest["trials"])
    if (t["name"] == GetParam()) trial = t;
  ASSERT_FALSE(trial.is_null()) << GetParam() << " is not in the manifest";
  const fs::path dir = fs::temp_directory_path() / ("topocover_regression_" + GetParam());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string arena = (kRoot / trial["arena"].get<std::string>()).string();
  auto r = Topocover("calibrate floor --points " +
                     (kRoot / "datasets/overhead-arena/calibrationPoints.xml").string() +
                     " --out " + (dir / "floor.yml").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = Topocover("render --truth " + (kRoot / trial["truth"].get<std::string>()).string() +
                " --floor " + (dir / "floor.yml").string() + " --fps " +
                std::to_string(trial["render_fps"].get<int>()) + " --background " +
                (kRoot / "datasets/overhead-arena/background.png").string() +
                " --arena " + arena + " --out " + (dir / "run.avi").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = Topocover("evaluate " + (dir / "run.avi").string() + " --floor " +
                    (dir / "floor.yml").string() + " --arena " + arena + " --log " +
                    (kRoot / trial["log"].get<std::string>()).string() + " --out " +
                    (dir / "eval").string() + " --json",
                false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json got = nlohmann::json::parse(r.out);
  const double c = got["C"], l = got["L"];
  const double c_expected = trial["C"], l_expected = trial["L"];
  const double c_truth = trial["C_truth"], l_truth = trial["L_truth"];
  std::printf(
      "%s: C %.4f (expected %.4f, truth %.4f)  L %.4f (expected %.4f, truth %.4f)\n",
      GetParam().c_str(), c, c_expected, c_truth, l, l_expected, l_truth);
  EXPECT_NEAR(c, c_expected, trial["tolerance"]["C_abs"].get<double>());
  EXPECT_NEAR(l, l_expected, trial["tolerance"]["L_rel"].get<double>() * l_expected);
  // Accuracy against the truth (issue goals: 0.5 percentage points, 2%).
  EXPECT_NEAR(c, c_truth, 0.005);
  EXPECT_NEAR(l, l_truth, 0.02 * l_truth);
  // The encoders and the video agree on the path (no slip in these trials).
  EXPECT_NEAR(got["encoder_path_mm"].get<double>(), got["path_length_mm"].get<double>(),
              0.01 * got["path_length_mm"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Datasets, Trial,
                         ::testing::Values("box_cylinder", "two_rooms", "pillars",
                                           "l_shape", "diagonal"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

TEST(TrialManifest, HasFiveTrialsEachUnderTwoMegabytes) {
  const nlohmann::json m = Manifest();
  ASSERT_GE(m["trials"].size(), 5u);
  for (const nlohmann::json& t : m["trials"]) {
    std::uintmax_t bytes = 0;
    for (const char* key : {"truth", "log"})
      bytes += fs::file_size(kRoot / t[key].get<std::string>());
    EXPECT_LT(bytes, 2u << 20) << t["name"];
    EXPECT_TRUE(fs::exists(kRoot / t["arena"].get<std::string>())) << t["name"];
  }
}

}  // namespace
