#include "topocover/environment/environment_format.h"

#include <gtest/gtest.h>

#include <random>

namespace topocover {
namespace {

TEST(EnvironmentWriter, ParseOfWriteIsIdentityOnRandomEnvironments) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coord(-5.0, 60.0);
  std::uniform_int_distribution<int> side(1, 200);
  for (int trial = 0; trial < 200; ++trial) {
    Environment env;
    env.unit = trial % 5 == 0 ? LengthUnit::kMillimetres : LengthUnit::kCells;
    env.width = side(rng);
    env.height = side(rng);
    if (env.unit == LengthUnit::kMillimetres) env.width += 0.1 * (trial % 7);
    for (int k = 0; k < trial % 9; ++k) {
      if (rng() % 2) {
        env.shapes.push_back(LineShape{coord(rng), coord(rng), coord(rng), coord(rng)});
      } else {
        env.shapes.push_back(
            CircleShape{coord(rng), coord(rng), std::abs(coord(rng)) / 7});
      }
    }
    if (trial % 3 == 0)
      env.start = StartSpec{coord(rng), 1.0 / 3.0, static_cast<Heading>(trial % 4)};
    const std::string text = WriteEnvironment(env);
    Result<Environment> back = ParseEnvironment(text, "written");
    ASSERT_TRUE(back.ok()) << back.error().ToString() << "\n" << text;
    EXPECT_EQ(*back, env) << text;
  }
}

TEST(EnvironmentWriter, WritesReadableStatements) {
  Environment env;
  env.width = 20;
  env.height = 10;
  env.shapes.push_back(LineShape{1, 2, 3, 4.5});
  env.shapes.push_back(CircleShape{5, 5, 0.1});
  env.start = StartSpec{2, 2, Heading::kWest};
  const std::string text = WriteEnvironment(env);
  EXPECT_NE(text.find("size 20 10\n"), std::string::npos);
  EXPECT_NE(text.find("line 1 2 3 4.5\n"), std::string::npos);
  EXPECT_NE(text.find("circle 5 5 0.1\n"), std::string::npos);
  EXPECT_NE(text.find("start 2 2 W\n"), std::string::npos);
}

}  // namespace
}  // namespace topocover
