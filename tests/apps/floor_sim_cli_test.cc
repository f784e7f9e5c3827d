// `topocover sim --arena` (the continuous floor, by sensor type), `topocover
// landmarks` and the batch's floor runs, end to end.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using topocover::testing::CliRun;
using topocover::testing::Topocover;

class FloorSimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("topocover_floor_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

constexpr const char* kBox = "units mm\nsize 400 400\nstart 60 60 N\n";

TEST_F(FloorSimCli, EachSensorTypeRunsToTheEndAndTheBodyNeverEntersAWall) {
  const std::string box = Write("box.env", kBox);
  for (const char* sensor : {"laser", "sonar", "ir", "grid"}) {
    const fs::path out = dir_ / sensor;
    const CliRun r = Topocover(
        "sim --arena " + box + " --sensor " + sensor + " --json --out " + out.string(),
        false);
    ASSERT_EQ(r.exit_code, 0) << sensor << ": " << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* key : {"C", "L", "path_length_mm", "contacts", "steps", "sensor",
                            "finished", "metrics_source"})
      EXPECT_TRUE(j.contains(key)) << sensor << " " << key;
    EXPECT_EQ(j["sensor"], sensor);
    EXPECT_TRUE(j["finished"].get<bool>()) << sensor;
    EXPECT_GT(j["C"].get<double>(), 0.5) << sensor;  // the ideal sectors: 0.62
    for (const char* file :
         {"run.json", "metrics.json", "heat_map.png", "truth.csv", "report.html"})
      EXPECT_TRUE(fs::exists(out / file)) << sensor << " " << file;
    // The truth, read here: the path's length is its segments' sum, and the body's
    // centre stays 27.5 mm inside the box's walls.
    std::ifstream csv(out / "truth.csv");
    std::string line;
    std::getline(csv, line);
    ASSERT_EQ(line, "t_s,x_mm,y_mm,theta_rad");
    double length = 0, px = 0, py = 0, worst = 1e9;
    bool first = true;
    while (std::getline(csv, line)) {
      std::stringstream ss(line);
      std::string t, x, y;
      std::getline(ss, t, ',');
      std::getline(ss, x, ',');
      std::getline(ss, y, ',');
      const double cx = std::stod(x), cy = std::stod(y);
      if (!first) length += std::hypot(cx - px, cy - py);
      first = false;
      px = cx;
      py = cy;
      worst = std::min({worst, cx, cy, 400 - cx, 400 - cy});
    }
    EXPECT_NEAR(length, j["path_length_mm"].get<double>(), 0.01 * length + 1) << sensor;
    EXPECT_GE(worst, 27.5 - 0.01) << sensor;
  }
}

TEST_F(FloorSimCli, ItsTruthIsAPathThatMetricsReadsBackToTheSameNumbers) {
  // The run's truth.csv, turns in place and repeated poses included, is a path file
  // (times strictly increasing): `topocover metrics --truth` gives the run's C and L.
  const std::string box = Write("box.env", kBox);
  const fs::path out = dir_ / "run";
  const CliRun run = Topocover(
      "sim --arena " + box + " --sensor ir --json --out " + out.string(), false);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json sim = nlohmann::json::parse(run.out);
  const CliRun back = Topocover(
      "metrics --truth " + (out / "truth.csv").string() + " --arena " + box + " --json",
      false);
  ASSERT_EQ(back.exit_code, 0) << back.out;
  const nlohmann::json m = nlohmann::json::parse(back.out);
  EXPECT_NEAR(m["C"].get<double>(), sim["C"].get<double>(), 1e-4);
  EXPECT_NEAR(m["L"].get<double>(), sim["L"].get<double>(), 1e-3);
}

TEST_F(FloorSimCli, TheInfraRedRobotCoversAnEmptyBoxAsTheZigzagDoes) {
  // 400 x 400 mm, a 55 mm body: C over the floor it can reach, at least 0.9.
  const CliRun r =
      Topocover("sim --arena " + Write("box.env", kBox) + " --sensor ir --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["C"].get<double>(), 0.9);
  EXPECT_LE(j["L"].get<double>(), 1.2);
}

TEST_F(FloorSimCli, TheWallGapIsTheOneAskedFor) {
  // The box's first and last strips follow its side walls: kept 3 mm from them
  // rather than the trials' 8, they sweep a band about 5 mm wider along each, up to
  // 2 x 5 x 345 mm^2 of the 159,351 the body can cover: C up by 0.02 at most
  // (measured 0.927 and 0.946).
  const std::string box = Write("box.env", kBox);
  auto coverage = [&](const std::string& extra) {
    const CliRun r =
        Topocover("sim --arena " + box + " --sensor ir --json" + extra, false);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return nlohmann::json::parse(r.out)["C"].get<double>();
  };
  EXPECT_GT(coverage(" --wall-gap 3") - coverage(""), 0.01);
}

// A room whose top wall falls 30 degrees below the sweep's direction (east) from
// the start's corner: each strip end up there lies about 32 mm below the last.
constexpr const char* kFallingWall =
    "units mm\nsize 620 620\nline 10 10 610 10\nline 610 10 610 260\n"
    "line 610 260 10 606.4\nline 10 606.4 10 10\nstart 45 45 N\n";

// The straight runs of a truth CSV (read by its column names) at least `least` mm
// long, by the direction each runs in (radians).
std::vector<double> StraightRuns(const fs::path& truth, double least) {
  std::ifstream in(truth);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  const auto column = [&](const char* name) {
    return std::find(names.begin(), names.end(), name) - names.begin();
  };
  const auto xi = column("x_mm"), yi = column("y_mm");
  std::vector<std::pair<double, double>> points;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    const double x = std::stod(cells.at(xi)), y = std::stod(cells.at(yi));
    if (points.empty() ||
        std::hypot(x - points.back().first, y - points.back().second) > 0.5)
      points.emplace_back(x, y);
  }
  std::vector<double> runs;
  double direction = 0, length = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double dx = points[k].first - points[k - 1].first,
                 dy = points[k].second - points[k - 1].second;
    const double a = std::atan2(dy, dx);
    if (length > 0 &&
        std::abs(std::remainder(a - direction, 2 * std::numbers::pi)) > 0.02) {
      if (length >= least) runs.push_back(direction);
      length = 0;
    }
    direction = a;
    length += std::hypot(dx, dy);
  }
  if (length >= least) runs.push_back(direction);
  return runs;
}

TEST_F(FloorSimCli, StripEndsAtAWallAtAnAngleAreJoinedAlongIt) {
  const std::string room = Write("falling.env", kFallingWall);
  auto run = [&](const std::string& joins) {
    const fs::path out = dir_ / joins;
    const CliRun r =
        Topocover("sim --arena " + room + " --sensor ir --json --join-walls " + joins +
                      " --out " + out.string(),
                  false);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return std::pair{nlohmann::json::parse(r.out), StraightRuns(out / "truth.csv", 45)};
  };
  const auto [joined, joined_runs] = run("true");
  const auto [plain, plain_runs] = run("false");
  // The robot drives from strip end to strip end along the wall: runs of about the
  // 63.5 mm between two strip ends (55 mm across at 30 degrees), from the 3 mm an
  // approach leaves to the 8 mm wall gap (5 degrees steeper than the wall) on the
  // line through the last two strip ends (as they scatter, measured 36 to 39
  // degrees below the sweep's direction).
  const double wall = -std::numbers::pi / 6;
  auto along_wall = [&](const std::vector<double>& runs) {
    return std::count_if(runs.begin(), runs.end(), [&](double a) {
      return std::abs(std::remainder(a - wall, 2 * std::numbers::pi)) <
             10 * std::numbers::pi / 180;
    });
  };
  EXPECT_GE(joined["joins"].get<int>(), 3) << joined.dump();
  EXPECT_EQ(joined["join_contacts"].get<int>(), 0);
  EXPECT_GE(along_wall(joined_runs), 3);
  EXPECT_EQ(plain["joins"].get<int>(), 0);
  EXPECT_EQ(along_wall(plain_runs), 0);
  // Each join saves the slide back along the strip, the step across and the next
  // strip start's close-in, and closes in on the wall itself (measured L 1.220
  // without, 1.210 with); the floor swept is no less (C 0.9157 and 0.9171).
  EXPECT_LT(joined["L"].get<double>(), plain["L"].get<double>() - 0.005);
  EXPECT_GE(joined["C"].get<double>(), plain["C"].get<double>() - 0.002);
}

TEST_F(FloorSimCli, ThePathByPartAddsUpToTheBodysTruePath) {
  const std::string room = Write("falling.env", kFallingWall);
  for (const std::string joins : {"true", "false"}) {
    const CliRun r = Topocover(
        "sim --arena " + room + " --sensor ir --json --join-walls " + joins, false);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const nlohmann::json& parts = j["path_by_part_mm"];
    double sum = 0;
    for (const auto& [name, mm] : parts.items()) {
      if (name != "total") sum += mm.get<double>();
    }
    EXPECT_NEAR(parts["total"].get<double>(), sum, 1e-6);
    // The parts are the odometry's straight lines from each command's start to its
    // end (no odometry noise here); the truth polyline bends where a move along a
    // wall steers sideways, so it is a little longer.
    const double truth = j["path_length_mm"].get<double>();
    EXPECT_LE(sum, truth + 1e-6) << joins;
    EXPECT_GT(sum, 0.99 * truth) << joins;
    EXPECT_GT(parts["strips"].get<double>(), 0.5 * truth) << joins;
    EXPECT_GT(parts["strip_ends"].get<double>(), 0.0) << joins;
    // Each join drives at least 45 mm along the wall (the test above).
    if (joins == "true") {
      EXPECT_GE(parts["joins"].get<double>(), 45.0 * j["joins"].get<int>());
    } else {
      EXPECT_EQ(parts["joins"].get<double>(), 0.0);
    }
  }
}

TEST_F(FloorSimCli, ACellEnvironmentRunsAtTheScaleGiven) {
  const std::string cells = Write("cells.env", "size 8 8\nstart 1 1 N\n");
  const CliRun no_scale = Topocover("sim --arena " + cells);
  EXPECT_EQ(no_scale.exit_code, 2);
  EXPECT_NE(no_scale.out.find("--cell-mm"), std::string::npos) << no_scale.out;
  const CliRun r =
      Topocover("sim --arena " + cells + " --cell-mm 55 --sensor laser --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // 8 x 8 cells of 55 mm: the floor a 55 mm body's centre can reach is 385 mm square,
  // the covered floor (the body's sweep) at most 440 x 440 mm.
  EXPECT_LE(j["covered_mm2"].get<double>(), 440.0 * 440.0 + 1);
  EXPECT_GT(j["C"].get<double>(), 0.8);
}

TEST_F(FloorSimCli, AFloorPlanRunsAtTheScaleGivenFromTheGridsStart) {
  const std::string plan =
      (fs::path(TOPOCOVER_DATASETS_DIR) / "floorplans/Freiburg52_scan.png").string();
  // The grid simulator's start for the same plan in 0.3 m cells: the floor run starts
  // at that cell's centre, 55 mm a cell.
  const CliRun grid = Topocover("sim --map " + plan + " --cell-size 0.3 --json", false);
  ASSERT_EQ(grid.exit_code, 0) << grid.out;
  const nlohmann::json start = nlohmann::json::parse(grid.out)["start"];
  const fs::path out = dir_ / "plan";
  const CliRun r = Topocover(
      "sim --arena " + plan + " --cell-size 0.3 --cell-mm 55 --sensor ir --json --out " +
          out.string(),
      false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_GT(nlohmann::json::parse(r.out)["C"].get<double>(), 0.8);
  std::ifstream csv(out / "truth.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  std::stringstream ss(first);
  std::string t, x, y;
  std::getline(ss, t, ',');
  std::getline(ss, x, ',');
  std::getline(ss, y, ',');
  EXPECT_NEAR(std::stod(x), (start["x"].get<double>() + 0.5) * 55, 1e-3);
  EXPECT_NEAR(std::stod(y), (start["y"].get<double>() + 0.5) * 55, 1e-3);
  const CliRun no_scale = Topocover("sim --arena " + plan + " --cell-size 0.3");
  EXPECT_EQ(no_scale.exit_code, 2);
  EXPECT_NE(no_scale.out.find("--cell-mm"), std::string::npos) << no_scale.out;
}

TEST_F(FloorSimCli, RefusesWhatItCannotRunNamingTheCause) {
  const std::string box = Write("box.env", kBox);
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {"sim --sensor laser", "--arena"},
      {"sim --arena " + box + " --planner random-bounce", "topological"},
      {"sim --arena " + box + " --sensor radar", "radar"},
      {"sim --arena " + Write("nostart.env", "units mm\nsize 400 400\n"), "start"},
      {"sim --arena " + Write("blocked.env",
                              "units mm\nsize 400 400\ncircle 60 60 40\nstart 60 60 N\n"),
       "no room"},
      {"sim --arena " + (dir_ / "missing.env").string(), "missing.env"},
      {"sim --arena " + box + " --laser-resolution-deg 0", "resolution"},
      {"sim --arena " + box + " --laser-range-mm 1e6", "laser-range-mm"},
      {"sim --arena " + box + " --wall-gap 50", "wall-gap"},
      {"sim --arena " + box + " --join-walls maybe", "join-walls"},
      {"sim --join-walls false", "--arena"},
      {"sim --arena " + box + " --band-passes often", "band-passes"},
      {"sim --band-passes false", "--arena"},
      {"landmarks --runs 0", "runs"},
      {"landmarks --sensor radar", "radar"},
  };
  for (const Case& c : cases) {
    const CliRun r = Topocover(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << ": " << r.out;
  }
}

TEST_F(FloorSimCli, LandmarksPrintsTheTableAndItsJson) {
  const CliRun r = Topocover("landmarks --sensor laser --runs 2 --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"situations", "detection_rate", "false_detections", "position_error_mm"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GE(j["situations"].size(), 30u);
  EXPECT_GE(j["detection_rate"].get<double>(), 0.9);
  const CliRun two = Topocover("landmarks --sensor laser,ir --runs 1 --json", false);
  ASSERT_EQ(two.exit_code, 0) << two.out;
  EXPECT_EQ(nlohmann::json::parse(two.out)["sensors"].size(), 2u);
}

TEST_F(FloorSimCli, ABatchRunsFloorRunsAndRefusesTheirUnknownKeys) {
  Write("box.env", kBox);
  const std::string manifest =
      Write("m.yml", "runs:\n  - kind: floor\n    arena: box.env\n    sensor: laser\n");
  const fs::path out = dir_ / "out";
  const CliRun r = Topocover("batch " + manifest + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  bool found = false;
  for (const auto& e : fs::directory_iterator(out)) {
    if (!fs::exists(e.path() / "run.done.json")) continue;
    std::ifstream in(e.path() / "run.done.json");
    const nlohmann::json done = nlohmann::json::parse(in);
    EXPECT_EQ(done["kind"], "floor");
    EXPECT_GT(done["summary"]["C"].get<double>(), 0.6);
    found = true;
  }
  EXPECT_TRUE(found);
  const std::string bad =
      Write("bad.yml", "runs:\n  - kind: floor\n    arena: box.env\n    range: 3\n");
  const CliRun refused = Topocover("batch " + bad + " --out " + (dir_ / "o2").string());
  EXPECT_EQ(refused.exit_code, 2) << refused.out;
  EXPECT_NE(refused.out.find("range"), std::string::npos) << refused.out;
}

}  // namespace
