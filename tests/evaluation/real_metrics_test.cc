// C and L on the floor, on hand-made runs with known answers.
#include "topocover/evaluation/real_metrics.h"

#include "topocover/gridworld/environment_format.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

Environment Arena(const std::string& text) {
  Result<Environment> env = ParseEnvironment(text, "arena.env");
  EXPECT_TRUE(env.ok()) << env.error().ToString();
  return *env;
}

// A boustrophedon of `strips` strips dx apart, from y0 to y1, starting at x0,
// sampled every 2 mm.
std::vector<std::optional<Point2d>> Zigzag(double x0, double y0, double y1, double dx,
                                           int strips, double* length) {
  std::vector<std::optional<Point2d>> path;
  *length = 0;
  for (int s = 0; s < strips; ++s) {
    const double x = x0 + s * dx;
    const bool up = s % 2 == 0;
    for (double t = 0; t <= y1 - y0; t += 2)
      path.push_back(Point2d{x, up ? y0 + t : y1 - t});
    *length += y1 - y0;
    if (s + 1 < strips) {
      for (double t = 2; t < dx; t += 2) path.push_back(Point2d{x + t, up ? y1 : y0});
      *length += dx;
    }
  }
  return path;
}

TEST(RealMetrics, APerfectZigzagOfARectangleGivesCOneAndLNearOne) {
  // 660 x 440 mm inside thin walls; 12 strips of 55 mm.
  const Environment env = Arena("units mm\nsize 660 440\n");
  Result<ArenaRaster> a = RasteriseArena(env, 2.0, 55.0, 2.0);
  ASSERT_TRUE(a.ok()) << a.error().ToString();
  double length = 0;
  const auto path = Zigzag(28.5, 28.5, 411.5, 55, 12, &length);
  const cv::Mat composite = PathComposite(path, 55.0, a->raster);
  const RealRunMetrics m = ComputeRealRunMetrics(*a, composite, length, 55.0);
  EXPECT_GT(m.metrics.coverage, 0.97);
  // ||Pm||: 12 strips of about the arena's height.
  EXPECT_NEAR(m.metrics.minimal_path_length, 12 * 436.0, 12 * 6.0);
  ASSERT_TRUE(m.metrics.l.has_value());
  EXPECT_NEAR(*m.metrics.l, length / (12 * 436.0), 0.05);
}

TEST(RealMetrics, AClosedOffRoomIsNotCoverable) {
  // 600 x 600 mm with its north-east quarter walled off, as khepera_l_shape.env.
  const Environment env =
      Arena("units mm\nsize 600 600\nline 300 600 300 300\nline 300 300 600 300\n");
  Result<ArenaRaster> a = RasteriseArena(env, 2.0, 55.0, 2.0);
  ASSERT_TRUE(a.ok());
  const double all = cv::countNonZero(a->coverable);
  ArenaRaster from_l = *a;
  ASSERT_TRUE(RestrictToReachable(&from_l, {60, 60}, 55.0));
  const double l_part = cv::countNonZero(from_l.coverable);
  ArenaRaster from_room = *a;
  ASSERT_TRUE(RestrictToReachable(&from_room, {450, 450}, 55.0));
  const double room = cv::countNonZero(from_room.coverable);

  EXPECT_NEAR(l_part / all, 0.75, 0.02);
  EXPECT_NEAR(room / all, 0.25, 0.02);
  EXPECT_NEAR(l_part + room, all, 0.001 * all);
  // Inside a wall the robot cannot be: nothing changes.
  ArenaRaster inside = *a;
  EXPECT_FALSE(RestrictToReachable(&inside, {300, 450}, 55.0));
  EXPECT_EQ(cv::countNonZero(inside.coverable), all);
}

TEST(RealMetrics, TheFootprintIsADiscOrARectangleAlongTheMotion) {
  RectifyOptions r;
  r.mm_per_px = 1.0;
  r.min_mm = {0, 0};
  r.max_mm = {600, 300};
  std::vector<std::optional<Point2d>> path;
  for (double x = 100; x <= 400; x += 5) path.push_back(Point2d{x, 150});
  // The disc's raster includes its boundary pixels: one more pixel across.
  const double disc = cv::countNonZero(PathComposite(path, 55.0, r));
  EXPECT_NEAR(disc, 300 * 56 + 3.14159 * 28 * 28, 0.025 * disc);
  Footprint tool;
  tool.shape = Footprint::Shape::kRectangle;
  tool.width_mm = 30;
  tool.length_mm = 55;
  const double rect = cv::countNonZero(PathComposite(path, tool, r));
  EXPECT_NEAR(rect, (300 + 55) * 30, 0.015 * rect);
  // Moving along y, the rectangle turns with the motion.
  std::vector<std::optional<Point2d>> up;
  for (double y = 50; y <= 250; y += 5) up.push_back(Point2d{300, y});
  const cv::Mat along_y = PathComposite(up, tool, r);
  EXPECT_NEAR(cv::countNonZero(along_y), (200 + 55) * 30, 0.015 * (255 * 30));
  EXPECT_EQ(along_y.at<std::uint16_t>(150, 300 + 20), 0);  // 20 mm aside: outside
  EXPECT_GT(along_y.at<std::uint16_t>(150, 300 + 10), 0);
  std::string why;
  tool.width_mm = 0;
  EXPECT_FALSE(tool.IsValid(&why));
}

TEST(RealMetrics, HalfTheArenaIsHalfTheCoverageAndDoubleTheL) {
  const Environment env = Arena("units mm\nsize 660 440\n");
  Result<ArenaRaster> a = RasteriseArena(env, 2.0, 55.0, 2.0);
  ASSERT_TRUE(a.ok());
  double length = 0;
  const auto path = Zigzag(28.5, 28.5, 411.5, 55, 6, &length);
  const RealRunMetrics m =
      ComputeRealRunMetrics(*a, PathComposite(path, 55.0, a->raster), length, 55.0);
  EXPECT_NEAR(m.metrics.coverage, 0.5, 0.03);
  EXPECT_NEAR(*m.metrics.l, 2.0 * *m.metrics.l0, 0.15);
}

TEST(RealMetrics, ObstaclesAreNotCoverableAndTheOriginPlacesTheArena) {
  const Environment env =
      Arena("units mm\nsize 600 600\norigin -300 -300\ncircle 300 300 100\n");
  Result<ArenaRaster> a = RasteriseArena(env, 2.0, 55.0, 2.0);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->raster.min_mm, (Point2d{-300, -300}));
  const Point2d centre_px = FloorToRectified(a->raster, {0, 0});
  EXPECT_EQ(a->coverable.at<uchar>(cvRound(centre_px.y), cvRound(centre_px.x)), 0);
  const Point2d open_px = FloorToRectified(a->raster, {-250, -250});
  EXPECT_EQ(a->coverable.at<uchar>(cvRound(open_px.y), cvRound(open_px.x)), 255);
}

TEST(RealMetrics, ThePathCompositeCountsPasses) {
  RectifyOptions r;
  r.mm_per_px = 2;
  r.min_mm = {0, 0};
  r.max_mm = {400, 400};
  std::vector<std::optional<Point2d>> path;
  for (double x = 50; x <= 350; x += 5) path.push_back(Point2d{x, 200});  // east
  path.push_back(std::nullopt);                                           // a loss
  for (double y = 50; y <= 350; y += 5) path.push_back(Point2d{200, y});  // north
  const cv::Mat c = PathComposite(path, 55.0, r);
  const Point2d cross = FloorToRectified(r, {200, 200});
  const Point2d single = FloorToRectified(r, {100, 200});
  EXPECT_GE(c.at<std::uint16_t>(cvRound(cross.y), cvRound(cross.x)), 2);
  EXPECT_GE(c.at<std::uint16_t>(cvRound(single.y), cvRound(single.x)), 1);
  const Point2d none = FloorToRectified(r, {100, 100});
  EXPECT_EQ(c.at<std::uint16_t>(cvRound(none.y), cvRound(none.x)), 0);
}

TEST(RealMetrics, ACellArenaIsRefused) {
  Result<ArenaRaster> a = RasteriseArena(Arena("size 20 20\n"), 2.0, 55.0);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("units mm"), std::string::npos);
}

}  // namespace
}  // namespace topocover
