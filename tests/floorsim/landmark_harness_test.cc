// The landmark harness on cases whose answers are known from the scene's geometry.
#include "topocover/floorsim/landmark_harness.h"

#include "topocover/floorsim/laser_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace topocover::floorsim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(LaneOccupancy, AFaceSeenSquareOnBeginsAndEndsWhereItStands) {
  // Readings straight to the left every 5 mm; a face 40 mm beside from 400 to 700.
  const LandmarkHarnessOptions o;
  LaneOccupancy lane(o, 1000);
  for (double x = 0; x < 1000; x += 5) {
    const bool face = x >= 400 && x < 700;
    lane.AddRay(x, kPi / 2, face ? std::optional<double>(40) : std::nullopt, 200);
  }
  const std::vector<LaneEvent> e = lane.Events();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_TRUE(e[0].blocked);
  EXPECT_NEAR(e[0].at_mm, 400, o.cell_mm);
  EXPECT_FALSE(e[1].blocked);
  EXPECT_NEAR(e[1].at_mm, 700, o.station_mm);
}

TEST(LaneOccupancy, OneStrayReadingAmongManyThatSeeThroughIsNotAnObstacle) {
  const LandmarkHarnessOptions o;
  LaneOccupancy lane(o, 1000);
  // A wall 100 mm beside, beyond the 82.5 mm lane, seen square on every 5 mm, and one
  // reading that fell 30 mm short.
  for (double x = 0; x < 1000; x += 5) lane.AddRay(x, kPi / 2, 100.0, 200);
  lane.AddRay(500, kPi / 2, 70.0, 200);
  EXPECT_TRUE(lane.Events().empty());
}

TEST(LaneOccupancy, ReadingsToTheRightSayNothingOfTheLane) {
  const LandmarkHarnessOptions o;
  LaneOccupancy lane(o, 1000);
  for (double x = 0; x < 1000; x += 5) lane.AddRay(x, -kPi / 2, 40.0, 200);
  EXPECT_TRUE(lane.Events().empty());
}

TEST(CanonicalSituations, ScaleWithTheBody) {
  LandmarkHarnessOptions khepera, big;
  big.body_diameter_mm = 110;
  big.strip_step_mm = 110;
  const std::vector<LandmarkSituation> a = CanonicalSituations(khepera);
  const std::vector<LandmarkSituation> b = CanonicalSituations(big);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].kind, b[k].kind);
    ASSERT_EQ(a[k].events.size(), b[k].events.size());
    for (std::size_t e = 0; e < a[k].events.size(); ++e)
      EXPECT_NEAR(b[k].events[e].at_mm, 2 * a[k].events[e].at_mm, 1e-9) << a[k].name;
  }
}

TEST(CanonicalSituations, APostBeyondTheLanesMiddleBlocksItAlongItsChord) {
  // A 20 mm post whose near face is 79.5 mm beside: its centre at 89.5, the lane's edge
  // at 82.5: the chord there is 2 sqrt(10^2 - 7^2) = 14.28 mm long.
  const LandmarkHarnessOptions o;
  for (const LandmarkSituation& s : CanonicalSituations(o)) {
    if (s.kind != "post" || std::abs(s.lateral_mm - 79.5) > 1e-9 ||
        s.world.discs[0].radius != 10)
      continue;
    ASSERT_EQ(s.events.size(), 2u);
    EXPECT_NEAR(s.events[1].at_mm - s.events[0].at_mm, 2 * std::sqrt(100.0 - 49.0), 1e-9);
    return;
  }
  FAIL() << "no 20 mm post at the lane's edge";
}

TEST(LandmarkHarness, AnExactLaserFindsEveryLandmarkWithinACell) {
  LaserOptions exact;
  exact.sigma_mm = 0;
  exact.quantum_mm = 0;
  LandmarkHarnessOptions o;
  o.runs = 1;
  const LandmarkReport r = RunLandmarkHarness(
      CanonicalSituations(o), [&] { return std::make_unique<LaserModel>(exact); },
      "laser", o);
  for (const SituationResult& s : r.situations) {
    EXPECT_EQ(s.detected, s.true_events) << s.name;
    EXPECT_EQ(s.false_detections, 0) << s.name;
    EXPECT_LE(s.position_error_mm, o.station_mm) << s.name;
  }
  EXPECT_DOUBLE_EQ(r.detection_rate, 1.0);
  const nlohmann::json j = r.ToJson();
  for (const char* key :
       {"situations", "detection_rate", "false_detections", "position_error_mm"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(LandmarkHarness, ASensorThatSeesNothingDetectsNothingAndInventsNothing) {
  LaserOptions blind;
  blind.max_range_mm = 1;  // nothing lies within a millimetre of the robot's centre
  LandmarkHarnessOptions o;
  o.runs = 2;
  const LandmarkReport r = RunLandmarkHarness(
      CanonicalSituations(o), [&] { return std::make_unique<LaserModel>(blind); },
      "laser", o);
  EXPECT_DOUBLE_EQ(r.detection_rate, 0.0);
  EXPECT_DOUBLE_EQ(r.false_per_run, 0.0);
}

TEST(LandmarkHarnessOptions, RefuseWhatNoHarnessCanRun) {
  std::string why;
  LandmarkHarnessOptions o;
  EXPECT_TRUE(o.IsValid(&why));
  o.runs = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("runs"), std::string::npos);
  o = {};
  o.cell_mm = 0;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace topocover::floorsim
