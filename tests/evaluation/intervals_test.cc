// The intervals of C and L against closed forms: a robot seen every 10 mm along a
// right angle whose corner falls between two frames, through an ideal camera looking
// straight down, with no calibration or tracking error; and the gap bridges.
#include "topocover/evaluation/intervals.h"

#include "topocover/evaluation/image_path.h"
#include "topocover/evaluation/real_metrics.h"
#include "topocover/evaluation/swept_region.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

namespace topocover {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 27.5;

// A camera 1000 mm above the floor's origin looking straight down, f = 1000 px: a
// pixel is a millimetre (x right, y flipped by the rotation about x).
FloorCalibration DownwardCamera() {
  FloorCalibration f;
  f.camera.fx = f.camera.fy = 1000;
  f.camera.cx = 320;
  f.camera.cy = 240;
  f.camera.width = 640;
  f.camera.height = 480;
  f.rotation = {kPi, 0, 0};
  f.translation = {0, 0, 1000};
  return f;
}

ArenaFloor Square(double half_mm) {
  Arena a;
  a.min_mm = {-half_mm, -half_mm};
  a.max_mm = {half_mm, half_mm};
  Result<ArenaFloor> f = BuildArenaFloor(a, 2 * kR);
  EXPECT_TRUE(f.ok());
  return std::move(*f);
}

// Positions every 10 mm from (-95, 0) to (-5, 0), then from (0, 5) to (0, 95): the
// corner at the origin lies between two frames.
std::vector<Point2d> RightAngle() {
  std::vector<Point2d> out;
  for (double x = -95; x <= -5 + 1e-9; x += 10) out.push_back({x, 0});
  for (double y = 5; y <= 95 + 1e-9; y += 10) out.push_back({0, y});
  return out;
}

RunForIntervals RunOf(const std::vector<Point2d>& floor_mm, const ArenaFloor& arena) {
  RunForIntervals run;
  run.floor = DownwardCamera();
  for (const Point2d& p : floor_mm) run.path.push_back({FloorToImage(run.floor, p), 0.0});
  const std::vector<std::optional<Point2d>> path = FloorPath(run.path, run.floor, 0, 45);
  const RealRunMetrics m = ComputeRealRunMetrics(
      arena, SweptRegion(path, run.footprint, 0.001), PathLength(path), run.dx_mm);
  run.c = m.metrics.coverage;
  run.l = m.metrics.l;
  return run;
}

TEST(ImagePath, ShortGapsAreBridgedStraightLongOnesAndEndsStayGaps) {
  std::vector<std::optional<Point2d>> p{
      std::nullopt, Point2d{0, 0}, std::nullopt, std::nullopt,  Point2d{30, 0},
      std::nullopt, std::nullopt,  std::nullopt, Point2d{0, 0}, std::nullopt};
  BridgeGaps(&p, 2);
  EXPECT_FALSE(p[0]);
  ASSERT_TRUE(p[2] && p[3]);
  EXPECT_NEAR(p[2]->x, 10, 1e-12);
  EXPECT_NEAR(p[3]->x, 20, 1e-12);
  EXPECT_FALSE(p[5] || p[6] || p[7]);  // three frames: longer than 2
  EXPECT_FALSE(p[9]);
  EXPECT_NEAR(PathLength(p), 30.0, 1e-12);
}

// The intervals are computed two ways: each resample's exact sweep (raster 0), and the
// estimate's exact C plus each resample's change to C on a raster (here at 0.5 and 1 mm
// per pixel, coarser than the default). The closed forms hold for all: to 1e-5 for the
// exact sweeps (their arcs), to 3e-4 (0.03 points of C) for the raster's changes.
struct Method {
  double raster_mm_per_px;
  double tolerance;
};
constexpr Method kMethods[] = {{0.0, 1e-5}, {0.5, 3e-4}, {1.0, 3e-4}};

TEST(Intervals, TheFarthestPathsReachTheCornerTheChordsCut) {
  const ArenaFloor arena = Square(200);
  const double coverable = 400.0 * 400.0 - (4 - kPi) * kR * kR;
  // The true path through the corner: two legs of 95 mm, a disc's sweep of them (the
  // legs' bands, less the square both count at the inner corner, the outer quarter
  // disc and the two end caps).
  const double swept = 2 * kR * 190 - kR * kR + kPi * kR * kR / 4 + kPi * kR * kR;
  const double truth_c = swept / coverable;
  const RunForIntervals run = RunOf(RightAngle(), arena);
  EXPECT_LT(run.c, truth_c);  // the chords cut the corner
  for (const Method& method : kMethods) {
    SCOPED_TRACE(method.raster_mm_per_px);
    IntervalOptions o;
    o.min_track_sigma_px = 0;
    o.raster_mm_per_px = method.raster_mm_per_px;
    const MetricIntervals iv = ResampleIntervals(arena, run, o);
    EXPECT_LE(iv.c.lo, run.c);
    EXPECT_GE(iv.c.hi, truth_c - method.tolerance);
    // The farthest path reaches the corner (and a frame's step past each end), not
    // much beyond: the ends add 2 x 10 mm of band.
    EXPECT_LE(iv.c.hi, (swept + 2 * 2 * kR * 10) / coverable + method.tolerance);
    EXPECT_EQ(iv.resamples, 30);
  }
}

TEST(Intervals, AStraightRunWithoutErrorsHasOnlyItsEndsToGo) {
  // Seen every 10 mm along a straight line at constant speed: the chords are the
  // path; only the runs' ends may reach a step farther.
  const ArenaFloor arena = Square(200);
  std::vector<Point2d> line;
  for (double x = -100; x <= 100 + 1e-9; x += 10) line.push_back({x, 0});
  const RunForIntervals run = RunOf(line, arena);
  const double coverable = 400.0 * 400.0 - (4 - kPi) * kR * kR;
  for (const Method& method : kMethods) {
    SCOPED_TRACE(method.raster_mm_per_px);
    IntervalOptions o;
    o.min_track_sigma_px = 0;
    o.arc_tolerance_mm = 0.001;  // the estimate's
    o.raster_mm_per_px = method.raster_mm_per_px;
    const MetricIntervals iv = ResampleIntervals(arena, run, o);
    // The chords' resamples are the estimate's path: its C exactly, either way.
    EXPECT_NEAR(iv.c.lo, run.c, 1e-9);
    EXPECT_NEAR(iv.c.hi, run.c + 2 * 2 * kR * 10 / coverable, method.tolerance);
  }
}

TEST(Intervals, AGapAtAStripsEndMayHideAU) {
  // Up a strip, across 2 r, down the next; the frames across the end are lost. The
  // straight bridge cuts the U; the farthest bridge, as long as the robot went, holds
  // the U's area.
  const ArenaFloor arena = Square(200);
  std::vector<Point2d> seen;
  std::vector<bool> lost;
  for (double y = -100; y <= 100 + 1e-9; y += 5) seen.push_back({-kR, y});
  for (double x = -kR + 5; x <= kR - 5 + 1e-9; x += 5) seen.push_back({x, 100});
  for (double y = 100; y >= -100 - 1e-9; y -= 5) seen.push_back({kR, y});
  RunForIntervals truth_run = RunOf(seen, arena);
  // The same run with the 20 frames around the top lost.
  RunForIntervals run = truth_run;
  const std::size_t top = 40 + 5;  // the across run's middle
  for (std::size_t k = top - 10; k < top + 10; ++k) run.path[k].px.reset();
  const std::vector<std::optional<Point2d>> bridged =
      FloorPath(run.path, run.floor, 0, 45);
  const RealRunMetrics m = ComputeRealRunMetrics(
      arena, SweptRegion(bridged, run.footprint, 0.001), PathLength(bridged), run.dx_mm);
  run.c = m.metrics.coverage;
  run.l = m.metrics.l;
  EXPECT_LT(run.c, truth_run.c);
  for (const Method& method : kMethods) {
    SCOPED_TRACE(method.raster_mm_per_px);
    IntervalOptions o;
    o.min_track_sigma_px = 0;
    o.between_frames = false;
    o.raster_mm_per_px = method.raster_mm_per_px;
    const MetricIntervals iv = ResampleIntervals(arena, run, o);
    EXPECT_LE(iv.c.lo, run.c);
    EXPECT_GE(iv.c.hi, truth_run.c - 1e-4 - method.tolerance);
  }
}

TEST(Intervals, TheRastersChangesOfCAreTheExactSweepsChanges) {
  // A zigzag of 6 strips of 300 mm, 50 mm apart, through the downward camera, moved
  // by 1 mm steps of a seeded walk (every frame on its own, as tracking noise moves
  // them) and shifted whole by up to 20 mm: the change to C on the raster equals the
  // change of the exact sweeps within 2e-4 at the default resolution (docs/evaluation.md
  // gives the largest difference at 0.25, 0.5 and 1 mm per pixel).
  const ArenaFloor arena = Square(250);
  std::vector<Point2d> zigzag;
  for (int s = 0; s < 6; ++s) {
    const double x = -125 + 50.0 * s;
    for (int k = 0; k <= 30; ++k)
      zigzag.push_back({x, s % 2 == 0 ? -150 + 10.0 * k : 150 - 10.0 * k});
  }
  Footprint footprint;
  const double mm_per_px = IntervalOptions{}.raster_mm_per_px;
  Result<RectifyOptions> raster = ArenaRasterOptions(arena, mm_per_px);
  ASSERT_TRUE(raster.ok());
  const cv::Mat coverable = RasteriseRegion(arena.coverable, *raster);
  const double pixels = cv::countNonZero(coverable);
  auto exact_c = [&](const std::vector<std::optional<Point2d>>& p) {
    return ComputeRealRunMetrics(arena, SweptRegion(p, footprint, 0.001), 1.0, 55.0)
        .metrics.coverage;
  };
  auto raster_c = [&](const std::vector<std::optional<Point2d>>& p) {
    cv::Mat m = SweptMask(p, footprint, *raster);
    cv::bitwise_and(m, coverable, m);
    return cv::countNonZero(m) / pixels;
  };
  const std::vector<std::optional<Point2d>> base(zigzag.begin(), zigzag.end());
  std::uint64_t state = 12345;
  auto uniform = [&] {  // SplitMix64 in [-1, 1)
    state += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) / 4503599627370496.0 - 1.0;
  };
  double worst = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Point2d shift{20 * uniform(), 20 * uniform()};
    std::vector<std::optional<Point2d>> moved;
    for (const Point2d& p : zigzag)
      moved.push_back(Point2d{p.x + shift.x + uniform(), p.y + shift.y + uniform()});
    const double exact = exact_c(moved) - exact_c(base);
    const double drawn = raster_c(moved) - raster_c(base);
    worst = std::max(worst, std::abs(drawn - exact));
    EXPECT_NEAR(drawn, exact, 2e-4) << "trial " << trial;
  }
  std::printf("largest difference of the changes: %.2e\n", worst);
}

TEST(SweptMask, IsThePathCompositesSetPixels) {
  const ArenaFloor arena = Square(200);
  Result<RectifyOptions> raster = ArenaRasterOptions(arena, 2.0);
  ASSERT_TRUE(raster.ok());
  const std::vector<std::optional<Point2d>> path{Point2d{-100, -50}, Point2d{-20, -48},
                                                 std::nullopt, Point2d{30, 60},
                                                 Point2d{90, 10}};
  for (const Footprint::Shape shape :
       {Footprint::Shape::kDisc, Footprint::Shape::kRectangle}) {
    Footprint f;
    f.shape = shape;
    f.width_mm = 50;
    f.length_mm = 70;
    const cv::Mat composite = PathComposite(path, f, *raster) > 0;
    const cv::Mat mask = SweptMask(path, f, *raster);
    EXPECT_EQ(cv::countNonZero(composite != mask), 0);
    EXPECT_GT(cv::countNonZero(mask), 1000);
  }
}

TEST(Intervals, OptionsAreChecked) {
  IntervalOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.resamples = 5;
  EXPECT_FALSE(o.IsValid(&why));
  o = IntervalOptions{};
  o.height_sigma_mm = -1;
  EXPECT_FALSE(o.IsValid(&why));
  o = IntervalOptions{};
  o.min_track_sigma_px = -0.1;
  EXPECT_FALSE(o.IsValid(&why));
  o = IntervalOptions{};
  o.raster_mm_per_px = -1;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace topocover
