// Telling whether two recordings of a path are one run, without a common clock.
#include "topocover/evaluation/path_shape.h"

#include <gtest/gtest.h>

#include <cmath>

namespace topocover {
namespace {

std::vector<Point2d> Zigzag(int strips, double length, double dx, double step) {
  std::vector<Point2d> p;
  for (int s = 0; s < strips; ++s) {
    for (double t = 0; t <= length; t += step)
      p.push_back({s * dx, s % 2 == 0 ? t : length - t});
  }
  return p;
}

TEST(AlignedPathRms, TheSamePathMovedAndSampledDifferentlyIsNearZero) {
  const std::vector<Point2d> floor = Zigzag(6, 400, 55, 2);
  // The odometry's frame: rotated by 90 degrees, shifted, sampled every 7 mm.
  std::vector<Point2d> odometry;
  for (const Point2d& q : Zigzag(6, 400, 55, 7))
    odometry.push_back({-q.y + 300, q.x - 120});
  const std::optional<double> rms = AlignedPathRms(floor, odometry);
  ASSERT_TRUE(rms.has_value());
  EXPECT_LT(*rms, 2.0);
}

TEST(AlignedPathRms, AnotherRunIsFarOff) {
  const std::optional<double> rms =
      AlignedPathRms(Zigzag(6, 400, 55, 2), Zigzag(4, 600, 55, 2));
  ASSERT_TRUE(rms.has_value());
  EXPECT_GT(*rms, 50.0);
}

TEST(AlignedPathRms, NeedsTwoDistinctPoints) {
  EXPECT_FALSE(AlignedPathRms({{1, 1}}, Zigzag(2, 100, 55, 2)).has_value());
  EXPECT_FALSE(AlignedPathRms({{1, 1}, {1, 1}}, Zigzag(2, 100, 55, 2)).has_value());
}

}  // namespace
}  // namespace topocover
