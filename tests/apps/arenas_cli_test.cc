// CTest label `arenas`: a fixed sample of the generated Khepera-scale arenas
// (`topocover env --random-arena SEED`, every kind: passages, boxes, convex, regular
// and concave polygons), each covered by the floor robot carrying the Khepera's
// infra-red sensors (`topocover sim --arena A --sensor ir`). Issue 18's goal
// (CoverageGoal: C >= 0.95 and L <= 1.2) is met by none of the 40 of docs/khepera.md
// ("Generated arenas"), so it is printed per arena and counted, not asserted. What is
// asserted is what every run of the 40 reaches: the run ends "coverage complete", C at
// least 0.75, and on a passage arena at least 0.8 (both rooms entered: seeds 2 and 9,
// covering one of their two rooms alone, ended at 0.569 and 0.667); and the sample's
// median C of at least 0.875 (measured 0.890). The contacts of each run are printed, and
// beside each run the known-map oracle's C and L (`topocover floor-oracle`, strips north
// as the controller's, 3 mm kept from the walls): each run's C is at least 0.88 of the
// oracle's (0.895 to 1.009 on the sample, 0.896 the least of the 40).
#include "topocover/core/coverage_goal.h"

#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using topocover::testing::CliRun;
using topocover::testing::Topocover;

struct Sample {
  int seed;
  const char* kind;  // as the generator names it on the file's first line
};

// Two of each kind the generator makes, one regular polygon (15 of the 40 are).
constexpr Sample kSample[] = {{2, "passage"},  {9, "passage"},  {6, "boxes"},
                              {13, "boxes"},   {7, "convex"},   {10, "convex"},
                              {19, "regular"}, {24, "concave"}, {25, "concave"}};

TEST(Arenas, EveryRunOfTheSampleCoversItsArenaAndReportsItsContacts) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("topocover_arenas_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  int meeting = 0;
  std::vector<double> coverage;
  std::printf(
      "| seed | kind | C | L | contacts | goal | oracle C | oracle L |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Sample& s : kSample) {
    const CliRun env = Topocover("env --random-arena " + std::to_string(s.seed), false);
    ASSERT_EQ(env.exit_code, 0) << env.out;
    ASSERT_NE(env.out.find(std::string(": ") + s.kind), std::string::npos)
        << "seed " << s.seed << " is not a " << s.kind << " arena:\n"
        << env.out;
    const fs::path arena = dir / ("arena_" + std::to_string(s.seed) + ".env");
    std::ofstream(arena) << env.out;
    const CliRun run =
        Topocover("sim --arena " + arena.string() + " --sensor ir --json", false);
    ASSERT_EQ(run.exit_code, 0) << "seed " << s.seed << ": " << run.out;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    const double c = j["C"].get<double>(), l = j["L"].get<double>();
    const bool goal = topocover::CoverageGoal{}.MetBy(c, l);
    meeting += goal ? 1 : 0;
    coverage.push_back(c);
    const CliRun oracle =
        Topocover("floor-oracle --arena " + arena.string() + " --json", false);
    ASSERT_EQ(oracle.exit_code, 0) << "seed " << s.seed << ": " << oracle.out;
    const nlohmann::json o = nlohmann::json::parse(oracle.out);
    const double oc = o["C"].get<double>();
    std::printf("| %d | %s | %.3f | %.3f | %d | %s | %.3f | %.3f |\n", s.seed, s.kind, c,
                l, j["contacts"].get<int>(), goal ? "met" : "not met", oc,
                o["L"].get<double>());
    EXPECT_GE(c, 0.88 * oc) << "seed " << s.seed << ": against a known map's zigzag";
    EXPECT_EQ(j["reason"], "coverage complete") << "seed " << s.seed;
    EXPECT_GE(c, 0.75) << "seed " << s.seed;
    if (std::string(s.kind) == "passage") {
      EXPECT_GE(c, 0.8) << "seed " << s.seed << ": a room never entered";
    }
  }
  std::printf("%d of %zu arenas meet %s\n", meeting, std::size(kSample),
              topocover::CoverageGoal{}.Describe().c_str());
  ASSERT_EQ(coverage.size(), std::size(kSample));
  std::nth_element(coverage.begin(), coverage.begin() + coverage.size() / 2,
                   coverage.end());
  EXPECT_GE(coverage[coverage.size() / 2], 0.875) << "the sample's median C";
  fs::remove_all(dir);
}

TEST(Arenas, ARobotBoxedInLooksAtItsBlockedNeighboursBeforeItEnds) {
  // The ring of datasets/environments at 55 mm a cell, the floor robot with infra-red:
  // its run came to a cell whose four neighbours were all held blocked and ended
  // "coverage complete" at C 0.546, the ring's far side never entered. Looking straight
  // at each neighbour that readings may still clear before ending opens the way on:
  // C 0.967.
  const std::string ring = std::string(TOPOCOVER_DATASETS_DIR) + "/environments/ring.env";
  const CliRun run =
      Topocover("sim --arena " + ring + " --cell-mm 55 --sensor ir --json", false);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["reason"], "coverage complete");
  EXPECT_GE(j["C"].get<double>(), 0.95);
}

}  // namespace
