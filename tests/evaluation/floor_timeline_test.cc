// Coverage over the course of a run on the floor, against closed forms: a disc of
// radius r sweeping a straight line of length d covers 2 r d + pi r^2, all of it new;
// driving back over it is all transit, and passes again over all but the disc where
// it turned round (the floor under the disc there is not entered again).
#include "topocover/evaluation/floor_timeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace topocover {
namespace {

constexpr double kR = 27.5, kD = 200.0, kPi = std::numbers::pi;

// 400 x 400 mm of coverable floor at 0.5 mm a pixel.
constexpr double kMmPerPx = 0.5, kPxArea = kMmPerPx * kMmPerPx, kFloor = 400.0 * 400.0;
ArenaRaster OpenFloor() {
  ArenaRaster r;
  r.raster.mm_per_px = kMmPerPx;
  r.raster.min_mm = {-200, -200};
  r.raster.max_mm = {200, 200};
  r.free = cv::Mat(800, 800, CV_8U, cv::Scalar(255));
  r.coverable = r.free.clone();
  return r;
}

// From x = `from` to `to` along y = 0 at 40 mm/s, a point every mm, after `path`.
void Drive(double from, double to, std::vector<std::optional<Point2d>>* path,
           std::vector<double>* t) {
  const int n = static_cast<int>(std::lround(std::abs(to - from)));
  for (int k = path->empty() ? 0 : 1; k <= n; ++k) {
    path->push_back(Point2d{from + (to - from) * k / n, 0.0});
    t->push_back(t->empty() ? 0.0 : t->back() + 1.0 / 40.0);
  }
}

TEST(FloorCoverage, AStraightRunIsAllProductiveAndCoversItsCapsule) {
  std::vector<std::optional<Point2d>> path;
  std::vector<double> t;
  Drive(-kD / 2, kD / 2, &path, &t);
  const ArenaRaster floor = OpenFloor();
  cv::Mat heat;
  const RunCoverage r = *FloorCoverage(path, t, 2 * kR, floor, &heat);
  const double capsule = 2 * kR * kD + kPi * kR * kR;  // 13,376 mm^2
  EXPECT_NEAR(r.curve.back().second * kFloor, capsule, 0.01 * capsule);
  EXPECT_NEAR(r.path_length, kD, 1e-9);
  EXPECT_NEAR(r.productive_path, kD, 0.02 * kD);
  EXPECT_NEAR(r.transit_path, 0.0, 0.02 * kD);
  EXPECT_LT(r.overlap_ratio, 0.01);
  // C(t) grows linearly while the band is laid: half the band at half the time.
  const double half_t = t.back() / 2;
  for (const auto& [ti, c] : r.curve) {
    if (ti < half_t) continue;
    // The disc at the start, the band up to the middle, the disc there.
    EXPECT_NEAR(c * kFloor, kPi * kR * kR + kR * kD, 0.01 * capsule);
    break;
  }
  EXPECT_EQ(heat.at<std::uint16_t>(400, 400), 1);  // passed once
}

TEST(FloorCoverage, DrivingBackIsAllTransitAndPassesAgainOverAllButTheTurn) {
  std::vector<std::optional<Point2d>> path;
  std::vector<double> t;
  Drive(-kD / 2, kD / 2, &path, &t);
  Drive(kD / 2, -kD / 2, &path, &t);
  cv::Mat heat;
  const RunCoverage r = *FloorCoverage(path, t, 2 * kR, OpenFloor(), &heat);
  const double capsule = 2 * kR * kD + kPi * kR * kR, turn = kPi * kR * kR;
  EXPECT_NEAR(r.path_length, 2 * kD, 1e-9);
  EXPECT_NEAR(r.transit_path, kD, 0.02 * kD);
  EXPECT_NEAR(r.productive_path, kD, 0.02 * kD);
  EXPECT_NEAR(r.overlap_ratio, (capsule - turn) / capsule, 0.01);
  EXPECT_NEAR(r.once * kPxArea, turn, 0.02 * turn);
  EXPECT_EQ(heat.at<std::uint16_t>(400, 400), 2);
  // The run's final C is reached at the end of the outward pass.
  EXPECT_NEAR(*r.time_to_final[3], kD / 40.0, 0.1);
}

TEST(FloorCoverage, ALossIsNotSweptAndThePathResumesWithItsDisc) {
  std::vector<std::optional<Point2d>> path{Point2d{-50, 0}, std::nullopt, Point2d{50, 0}};
  const std::vector<double> t{0, 1, 2};
  const RunCoverage r = *FloorCoverage(path, t, 2 * kR, OpenFloor());
  EXPECT_NEAR(r.curve.back().second * kFloor, 2 * kPi * kR * kR,
              0.01 * 2 * kPi * kR * kR);
  EXPECT_EQ(r.path_length, 0.0);
}

TEST(FloorCoverage, APathAndTimesOfDifferentLengthsAreAnError) {
  const std::vector<std::optional<Point2d>> path{Point2d{0, 0}, Point2d{1, 0}};
  const Result<RunCoverage> r = FloorCoverage(path, {0.0}, 2 * kR, OpenFloor());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("2 positions but 1 times"), std::string::npos);
}

}  // namespace
}  // namespace topocover
