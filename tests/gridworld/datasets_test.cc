// Every environment shipped in datasets/environments parses, rasterises, has a
// start, and survives a write/parse round trip.
#include "topocover/environment/default_environment.h"
#include "topocover/environment/environment_format.h"
#include "topocover/gridworld/grid_world.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace topocover {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> EnvironmentFiles() {
  std::vector<fs::path> files;
  for (const auto& e :
       fs::directory_iterator(fs::path(TOPOCOVER_DATASETS_DIR) / "environments")) {
    if (e.path().extension() == ".env") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

long long Reachable(const GridWorld& w) {
  const Grid<std::uint8_t> reachable = w.ReachableFrom(w.start().cell);
  long long n = 0;
  for (auto v : reachable.data()) n += v;
  return n;
}

TEST(Datasets, AtLeastEightEnvironmentsAllLoad) {
  const auto files = EnvironmentFiles();
  EXPECT_GE(files.size(), 8u);
  for (const fs::path& f : files) {
    Result<Environment> env = LoadEnvironmentFile(f.string());
    ASSERT_TRUE(env.ok()) << env.error().ToString();
    Result<Environment> again = ParseEnvironment(WriteEnvironment(*env), "written");
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(*again, *env) << f;
    Result<WorldMap> map = Rasterize(*env);
    ASSERT_TRUE(map.ok()) << map.error().ToString();
    Result<GridWorld> world = GridWorld::Create(std::move(*map));
    ASSERT_TRUE(world.ok()) << world.error().ToString();
    EXPECT_GT(Reachable(*world), 50) << f;
  }
}

TEST(Datasets, TheCorridorIsExactlyThreeCellsWideAndConnectsBothRooms) {
  Result<Environment> env = LoadEnvironmentFile(
      (fs::path(TOPOCOVER_DATASETS_DIR) / "environments/corridor_3.env").string());
  ASSERT_TRUE(env.ok());
  Result<GridWorld> w = GridWorld::Create(*Rasterize(*env));
  ASSERT_TRUE(w.ok());
  const Grid<std::uint8_t> reach = w->ReachableFrom(w->start().cell);
  EXPECT_TRUE(reach(40, 20));  // the east room
  for (int i = 21; i <= 30; ++i) {
    EXPECT_FALSE(w->IsObstacle({i, 13}) || w->IsObstacle({i, 14}) ||
                 w->IsObstacle({i, 15}));
    EXPECT_TRUE(w->IsObstacle({i, 12}) && w->IsObstacle({i, 16}));
    EXPECT_TRUE(w->IsStandable({i, 14}));
    EXPECT_FALSE(w->IsStandable({i, 13}) || w->IsStandable({i, 15}));
  }
}

TEST(Datasets, TheDefaultEnvironmentIsConnected) {
  Result<Environment> env =
      ParseEnvironment(DefaultEnvironmentText(), "embedded:default");
  ASSERT_TRUE(env.ok()) << env.error().ToString();
  Result<GridWorld> w = GridWorld::Create(*Rasterize(*env));
  ASSERT_TRUE(w.ok());
  long long standable = 0;
  for (auto v : w->standable().data()) standable += v;
  EXPECT_EQ(Reachable(*w), standable);
}

}  // namespace
}  // namespace topocover
