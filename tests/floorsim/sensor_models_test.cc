// Each sensor model against readings computed by hand.
#include "topocover/floorsim/ideal_sector_model.h"
#include "topocover/floorsim/infrared_model.h"
#include "topocover/floorsim/laser_model.h"
#include "topocover/floorsim/sonar_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace topocover::floorsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

FloorWorld WallAcrossX(double x) {
  FloorWorld w;
  w.walls.push_back({{x, -50000}, {x, 50000}});
  return w;
}

LaserOptions ExactLaser() {
  LaserOptions o;
  o.sigma_mm = 0;
  o.quantum_mm = 0;
  return o;
}

TEST(LaserModel, AWallSquareAheadReadsItsDistanceOverTheBeamsCosine) {
  const LaserModel laser(ExactLaser());
  ASSERT_EQ(laser.Specs().size(), 361u);  // 180 degrees at 0.5
  std::mt19937_64 rng(1);
  std::vector<RangeReading> r;
  laser.Read(WallAcrossX(1000), {0, 0, 0}, rng, &r);
  EXPECT_NEAR(laser.Specs()[180].bearing_rad, 0, 1e-12);
  EXPECT_NEAR(*r[180].distance, 1000, 1e-9);
  EXPECT_NEAR(*r[300].distance, 2000, 1e-6);  // 60 degrees left
  EXPECT_NEAR(*r[60].distance, 2000, 1e-6);   // 60 degrees right
  // 1000 / cos(89.5 deg) = 114,592 mm: beyond the 8 m range, no return.
  EXPECT_FALSE(r[359].distance.has_value());
}

TEST(LaserModel, AnObliqueWallReadsThePerpendicularOverTheCosineFromItsNormal) {
  // A wall through (1000, 0) at 30 degrees to the y axis: its normal points at -30
  // degrees, 1000 cos 30 = 866.03 mm from the robot.
  FloorWorld w;
  const double s = std::sin(30 * kDeg), c = std::cos(30 * kDeg);
  w.walls.push_back({{1000 - 5000 * s, -5000 * c}, {1000 + 5000 * s, 5000 * c}});
  const LaserModel laser(ExactLaser());
  std::mt19937_64 rng(1);
  std::vector<RangeReading> r;
  laser.Read(w, {0, 0, 0}, rng, &r);
  EXPECT_NEAR(*r[120].distance, 1000 * c, 1e-6);  // -30 degrees: square on
  EXPECT_NEAR(*r[180].distance, 1000, 1e-6);
  EXPECT_NEAR(*r[240].distance, 1000 * c / std::cos(60 * kDeg), 1e-6);
}

TEST(LaserModel, QuantisesAndAddsNoiseOfTheGivenSpread) {
  LaserOptions o = ExactLaser();
  o.quantum_mm = 10;
  std::mt19937_64 rng(7);
  std::vector<RangeReading> r;
  LaserModel(o).Read(WallAcrossX(1003), {0, 0, 0}, rng, &r);
  EXPECT_DOUBLE_EQ(*r[180].distance, 1000);
  o.quantum_mm = 0;
  o.sigma_mm = 5;
  const LaserModel noisy(o);
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    noisy.Read(WallAcrossX(1000), {0, 0, 0}, rng, &r);
    sum += *r[180].distance;
    sum2 += *r[180].distance * *r[180].distance;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1000, 0.3);  // 5 / sqrt(4000) = 0.08 mm standard error
  EXPECT_NEAR(sd, 5, 0.25);
}

TEST(LaserModel, ADiscReadsItsNearSideAndIsMissedPastItsTangent) {
  FloorWorld w;
  w.discs.push_back({{500, 0}, 100});  // tangent at asin(100 / 500) = 11.54 degrees
  LaserOptions o = ExactLaser();
  o.resolution_deg = 1;
  const LaserModel laser(o);
  std::mt19937_64 rng(1);
  std::vector<RangeReading> r;
  laser.Read(w, {0, 0, 0}, rng, &r);
  EXPECT_NEAR(*r[90].distance, 400, 1e-9);
  const double b = 11 * kDeg;
  EXPECT_NEAR(*r[101].distance,
              500 * std::cos(b) - std::sqrt(100 * 100 - std::pow(500 * std::sin(b), 2)),
              1e-6);
  EXPECT_FALSE(r[102].distance.has_value());
}

SonarOptions ExactSonar() {
  SonarOptions o;
  o.noise_fraction = 0;
  return o;
}

TEST(SonarModel, AWallSquareOnEchoesFromItsNearestPoint) {
  const SonarModel sonar(ExactSonar());
  ASSERT_EQ(sonar.Specs().size(), 16u);
  // Transducer 0 sits 27.5 mm ahead of the centre: a wall at 1027.5 is 1000 from it.
  EXPECT_NEAR(*sonar.Echo(WallAcrossX(1027.5), {0, 0, 0}, 0), 1000, 1e-9);
  std::mt19937_64 rng(1);
  std::vector<RangeReading> r;
  sonar.Read(WallAcrossX(1027.5), {0, 0, 0}, rng, &r);
  EXPECT_NEAR(*r[0].distance, 1027.5, 1e-9);  // from the robot's centre
}

FloorWorld WallWithNormalAt(double normal_deg, double distance) {
  // A wall `distance` from the origin whose normal (towards the origin) points
  // back along normal_deg + 180.
  const double a = normal_deg * kDeg;
  const Point2d foot{distance * std::cos(a), distance * std::sin(a)};
  const Point2d along{-std::sin(a), std::cos(a)};
  FloorWorld w;
  w.walls.push_back({{foot.x - 50000 * along.x, foot.y - 50000 * along.y},
                     {foot.x + 50000 * along.x, foot.y + 50000 * along.y}});
  return w;
}

TEST(SonarModel, AWallBeyondTheCriticalAngleIsASpecularMiss) {
  SonarOptions o = ExactSonar();
  o.ring_radius_mm = 0;
  const SonarModel sonar(o);
  // Normal 40 degrees off the axis: the cone's rays meet it at 25 to 55 degrees of
  // incidence, all beyond the critical 15: no echo.
  EXPECT_FALSE(sonar.Echo(WallWithNormalAt(40, 1000), {0, 0, 0}, 0).has_value());
  // Normal 25 degrees off: the cone's edge ray meets it at 10 degrees, the nearest
  // ray that comes back: 1000 / cos(10 degrees).
  EXPECT_NEAR(*sonar.Echo(WallWithNormalAt(25, 1000), {0, 0, 0}, 0),
              1000 / std::cos(10 * kDeg), 1e-6);
  // Normal 10 degrees off: the square-on ray is in the cone.
  EXPECT_NEAR(*sonar.Echo(WallWithNormalAt(10, 1000), {0, 0, 0}, 0), 1000, 1e-6);
}

TEST(SonarModel, APostIsHeardInsideTheConeAndNotOutside) {
  SonarOptions o = ExactSonar();
  o.ring_radius_mm = 0;
  const SonarModel sonar(o);
  FloorWorld inside, outside;
  inside.discs.push_back({{500 * std::cos(10 * kDeg), 500 * std::sin(10 * kDeg)}, 20});
  outside.discs.push_back({{500 * std::cos(25 * kDeg), 500 * std::sin(25 * kDeg)}, 20});
  // A post always sends the ray through its centre straight back.
  EXPECT_NEAR(*sonar.Echo(inside, {0, 0, 0}, 0), 480, 1e-6);
  // Its edges at 25 -/+ asin(20 / 500) = 22.7 to 27.3 degrees: outside the 15.
  EXPECT_FALSE(sonar.Echo(outside, {0, 0, 0}, 0).has_value());
}

TEST(SonarModel, MultipathReadsTheWholeWayOffTwoSurfaces) {
  // A wall at 45 degrees across the beam glances it up to a wall square above:
  // 500 mm there, 300 mm up.
  FloorWorld w;
  w.walls.push_back({{300, -200}, {780, 280}});
  w.walls.push_back({{-2000, 300}, {2000, 300}});
  SonarOptions o = ExactSonar();
  o.ring_radius_mm = 0;
  EXPECT_FALSE(SonarModel(o).Echo(w, {0, 0, 0}, 0).has_value());
  o.multipath = true;
  EXPECT_NEAR(*SonarModel(o).Echo(w, {0, 0, 0}, 0), 800, 1e-6);
}

TEST(SonarModel, NearEchoesComeBackAsTheMinimumRangeAndNoiseGrowsWithDistance) {
  SonarOptions o = ExactSonar();
  o.ring_radius_mm = 0;
  std::mt19937_64 rng(3);
  std::vector<RangeReading> r;
  SonarModel(o).Read(WallAcrossX(100), {0, 0, 0}, rng, &r);
  EXPECT_DOUBLE_EQ(*r[0].distance, 150);
  o.noise_fraction = 0.01;
  const SonarModel noisy(o);
  for (double d : {1000.0, 4000.0}) {
    double sum2 = 0;
    const int n = 3000;
    for (int k = 0; k < n; ++k) {
      noisy.Read(WallAcrossX(d), {0, 0, 0}, rng, &r);
      sum2 += std::pow(*r[0].distance - d, 2);
    }
    EXPECT_NEAR(std::sqrt(sum2 / n), 0.01 * d, 0.001 * d) << d;
  }
}

TEST(InfraredModel, AWhiteWallTwentyMillimetresAheadReadsTheCurvesValue) {
  InfraredOptions o;
  o.noise = 0;
  const InfraredModel ir(o);
  // The front sensors sit 24.5 mm ahead of the centre: a wall at 44.5 is 20 mm away.
  std::mt19937_64 rng(1);
  const std::array<int, 8> raw = ir.Raw(WallAcrossX(44.5), {0, 0, 0}, rng);
  EXPECT_EQ(raw[2], 450);
  EXPECT_EQ(raw[3], 450);
  EXPECT_EQ(raw[6], 80);  // the back: ambient
  std::vector<RangeReading> r;
  ir.Read(WallAcrossX(44.5), {0, 0, 0}, rng, &r);
  EXPECT_NEAR(*r[2].distance, 44.5, 0.01);  // the curve inverted, from the centre
  EXPECT_FALSE(r[6].distance.has_value());
}

TEST(InfraredModel, ADarkWallSendsBackLessLightAndSeemsFarther) {
  InfraredOptions o;
  o.noise = 0;
  o.reflectivity = 0.5;
  const InfraredModel ir(o);
  std::mt19937_64 rng(1);
  // 0.5 * 450 + 0.5 * 80 = 265; on the curve, 30 + 10 * (275 - 265) / (275 - 190).
  const std::array<int, 8> raw = ir.Raw(WallAcrossX(44.5), {0, 0, 0}, rng);
  EXPECT_EQ(raw[2], 265);
  EXPECT_NEAR(*InfraredModel::ReadingToDistance(265, 120), 30 + 100.0 / 85, 1e-6);
}

TEST(IdealSectorModel, ReadsTheNearestPointWithinEachSector) {
  const IdealSectorModel grid;
  std::mt19937_64 rng(1);
  std::vector<RangeReading> r;
  grid.Read(WallAcrossX(300), {0, 0, 0}, rng, &r);
  ASSERT_EQ(r.size(), 8u);
  EXPECT_NEAR(*r[0].distance, 300, 1e-9);  // [0, 45): the foot at 0
  EXPECT_NEAR(*r[7].distance, 300, 1e-9);  // [-45, 0): its edge ray at 0
  EXPECT_NEAR(*r[1].distance, 300 / std::cos(45 * kDeg), 1e-9);
  EXPECT_FALSE(r[2].distance.has_value());  // [90, 135): the wall lies behind
  FloorWorld post;
  post.discs.push_back({{200, 200}, 50});
  grid.Read(post, {0, 0, 0}, rng, &r);
  EXPECT_NEAR(*r[1].distance, std::hypot(200, 200) - 50, 1e-9);
  EXPECT_NEAR(*r[0].distance, std::hypot(200, 200) - 50, 1e-9);  // its edge ray at 45
  EXPECT_FALSE(r[4].distance.has_value());
}

TEST(SensorOptions, RefuseWhatNoSensorCanBe) {
  std::string why;
  LaserOptions l;
  l.resolution_deg = 0;
  EXPECT_FALSE(l.IsValid(&why));
  EXPECT_NE(why.find("laser"), std::string::npos);
  SonarOptions s;
  s.min_range_mm = 7000;
  EXPECT_FALSE(s.IsValid(&why));
  InfraredOptions i;
  i.reflectivity = 0;
  EXPECT_FALSE(i.IsValid(&why));
  EXPECT_TRUE(LaserOptions{}.IsValid(&why));
  EXPECT_TRUE(SonarOptions{}.IsValid(&why));
}

}  // namespace
}  // namespace topocover::floorsim

namespace topocover::floorsim {
namespace {

// A sonar echo worked out ray by ray with CastRay, as the model's description says.
std::optional<double> EchoRayByRay(const FloorWorld& w, const Pose2d& pose, int k,
                                   const SonarOptions& o) {
  const double bearing = 2 * std::numbers::pi * k / o.count;
  const Pose2d at{pose.x + o.ring_radius_mm * std::cos(pose.theta + bearing),
                  pose.y + o.ring_radius_mm * std::sin(pose.theta + bearing),
                  pose.theta + bearing};
  std::optional<double> first;
  for (int q = 0; q < o.rays_per_cone; ++q) {
    const double a =
        at.theta + DegToRad(0.5 * o.cone_deg) * (2.0 * q / (o.rays_per_cone - 1) - 1);
    const std::optional<RayHit> hit = CastRay(w, {at.x, at.y}, a, o.max_range_mm);
    if (hit && IncidenceAngle(*hit, a) <= DegToRad(o.critical_angle_deg))
      first = std::min(first.value_or(hit->distance), hit->distance);
  }
  return first;
}

TEST(SonarModel, TheConesRaysCastTogetherGiveTheEchoesCastOneByOne) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> at(-1000, 1000), len(-400, 400), turn(-3, 3);
  FloorWorld w;
  w.walls = {{{-1100, -1100}, {1100, -1100}},
             {{1100, -1100}, {1100, 1100}},
             {{1100, 1100}, {-1100, 1100}},
             {{-1100, 1100}, {-1100, -1100}}};
  for (int k = 0; k < 40; ++k) {
    const Point2d a{at(rng), at(rng)};
    w.walls.push_back({a, {a.x + len(rng), a.y + len(rng)}});
  }
  for (int k = 0; k < 8; ++k) w.discs.push_back({{at(rng), at(rng)}, 40});
  const SonarOptions o = ExactSonar();
  const SonarModel sonar(o);
  int compared = 0, differ = 0;
  for (int p = 0; p < 200; ++p) {
    const Pose2d pose{at(rng), at(rng), turn(rng)};
    for (int k = 0; k < o.count; ++k) {
      const std::optional<double> a = sonar.Echo(w, pose, k),
                                  b = EchoRayByRay(w, pose, k, o);
      ++compared;
      if (a.has_value() != b.has_value() || (a && std::abs(*a - *b) > 1e-6)) ++differ;
    }
  }
  EXPECT_EQ(differ, 0) << "of " << compared;
  // Where a robot's ring stands when its body touches a wall: a hair off the surface.
  differ = compared = 0;
  std::uniform_real_distribution<double> along(0.05, 0.95), hair(0.0, 0.02);
  for (int p = 0; p < 400; ++p) {
    const Segment& s = w.walls[static_cast<std::size_t>(p) % w.walls.size()];
    const double u = along(rng), ex = s.b.x - s.a.x, ey = s.b.y - s.a.y,
                 norm = std::hypot(ex, ey);
    const double side = p % 2 == 0 ? 1 : -1, gap = 27.5 + hair(rng);
    const Point2d foot{s.a.x + u * ex, s.a.y + u * ey};
    const Point2d centre{foot.x - side * gap * ey / norm,
                         foot.y + side * gap * ex / norm};
    const double facing = std::atan2(foot.y - centre.y, foot.x - centre.x);
    for (double twist : {0.0, 0.3, -0.7, 1.2}) {
      const Pose2d pose{centre.x, centre.y, facing + twist};
      for (int k = 0; k < o.count; ++k) {
        const std::optional<double> a = sonar.Echo(w, pose, k),
                                    b = EchoRayByRay(w, pose, k, o);
        ++compared;
        if (a.has_value() != b.has_value() || (a && std::abs(*a - *b) > 1e-6)) ++differ;
      }
    }
  }
  EXPECT_EQ(differ, 0) << "of " << compared << " beside a wall";
}

}  // namespace
}  // namespace topocover::floorsim
