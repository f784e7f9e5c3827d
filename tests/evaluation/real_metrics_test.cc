// C and L on the floor from an arena file, and the composites' pictures.
#include "topocover/evaluation/real_metrics.h"

#include "topocover/environment/environment_format.h"
#include "topocover/evaluation/swept_region.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

ArenaFloor FloorOf(const std::string& text, double diameter_mm = 55.0) {
  Result<Environment> env = ParseEnvironment(text, "arena.env");
  EXPECT_TRUE(env.ok()) << env.error().ToString();
  Result<Arena> arena = ArenaFromEnvironment(*env);
  EXPECT_TRUE(arena.ok()) << arena.error().ToString();
  Result<ArenaFloor> f = BuildArenaFloor(*arena, diameter_mm);
  EXPECT_TRUE(f.ok()) << f.error().ToString();
  return *f;
}

// Strips along y at x0, x0 + dx, ..., sampled every 2 mm, joined at alternate ends.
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

TEST(RealMetrics, HalfTheArenaIsHalfTheCoverageAndDoubleTheL) {
  ArenaFloor f = FloorOf("units mm\nsize 660 440\n");
  ASSERT_TRUE(RestrictToReachable(&f, {27.5, 27.5}));
  double length = 0;
  const auto path = Zigzag(27.5, 27.5, 412.5, 55, 6, &length);
  Footprint disc;
  const RealRunMetrics m =
      ComputeRealRunMetrics(f, SweptRegion(path, disc, 0.001), length, 55.0);
  EXPECT_NEAR(m.metrics.coverage, 0.5, 0.01);
  EXPECT_NEAR(*m.metrics.l, *m.metrics.l0 / m.metrics.coverage, 1e-9);
}

TEST(RealMetrics, TheOriginPlacesTheArenaOnTheFloor) {
  const ArenaFloor f =
      FloorOf("units mm\nsize 600 600\norigin -300 -300\ncircle 300 300 100\n");
  EXPECT_EQ(f.arena.min_mm, (Point2d{-300, -300}));
  EXPECT_FALSE(f.coverable.Covers({0, 0}));
  EXPECT_TRUE(f.coverable.Covers({-250, -250}));
  EXPECT_TRUE(f.coverable.Covers({-299.9, 0}));  // a wall's surface: floor up to it
}

TEST(RealMetrics, AWallStatementGivesLinesAThickness) {
  const ArenaFloor thin = FloorOf("units mm\nsize 600 600\nline 300 0 300 200\n");
  const ArenaFloor thick =
      FloorOf("units mm\nsize 600 600\nwall 10\nline 300 0 300 200\n");
  // The 10 mm wall, reaching 5 mm past its free end, takes 205 x 10 mm of floor; both
  // leave the same two corners where they meet the outline.
  EXPECT_NEAR(thin.coverable.AreaMm2() - thick.coverable.AreaMm2(), 205 * 10, 1.0);
}

TEST(RealMetrics, AnImageCompositeGivesTheRegionsCToItsPixels) {
  ArenaFloor f = FloorOf("units mm\nsize 660 440\n");
  ASSERT_TRUE(RestrictToReachable(&f, {27.5, 27.5}));
  double length = 0;
  const auto path = Zigzag(27.5, 27.5, 412.5, 55, 6, &length);
  Footprint disc;
  const RealRunMetrics exact =
      ComputeRealRunMetrics(f, SweptRegion(path, disc, 0.001), length, 55.0);
  for (double mm : {2.0, 1.0}) {
    Result<ArenaRaster> r = DrawArena(f, mm);
    ASSERT_TRUE(r.ok());
    const RealRunMetrics image = ComputeRealRunMetricsFromImage(
        f, *r, PathComposite(path, disc, r->raster), length, 55.0);
    EXPECT_NEAR(image.metrics.coverage, exact.metrics.coverage, 0.01) << mm;
    EXPECT_DOUBLE_EQ(image.metrics.minimal_path_length,
                     exact.metrics.minimal_path_length);
  }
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
  Result<Environment> env = ParseEnvironment("size 20 20\n", "cells.env");
  ASSERT_TRUE(env.ok());
  Result<Arena> a = ArenaFromEnvironment(*env);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("units mm"), std::string::npos);
}

}  // namespace
}  // namespace topocover
