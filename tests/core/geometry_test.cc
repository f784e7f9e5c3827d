#include "topocover/core/geometry.h"

#include <gtest/gtest.h>

#include <numbers>

namespace topocover {
namespace {

TEST(FromFrame, PlacesAPointOfARobotsStartFrameAtItsStartPose) {
  // Facing +y from (100, 50): 10 mm ahead is (100, 60), 10 mm to the left (90, 50).
  const Pose2d start{100.0, 50.0, std::numbers::pi / 2};
  const Point2d ahead = FromFrame(start, {10.0, 0.0});
  const Point2d left = FromFrame(start, {0.0, 10.0});
  EXPECT_NEAR(ahead.x, 100.0, 1e-12);
  EXPECT_NEAR(ahead.y, 60.0, 1e-12);
  EXPECT_NEAR(left.x, 90.0, 1e-12);
  EXPECT_NEAR(left.y, 50.0, 1e-12);
}

}  // namespace
}  // namespace topocover
