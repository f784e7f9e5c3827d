// The exact floor geometry against closed forms: coverable areas of rectangles, discs,
// annuli, L-shapes and rooms with a cylinder; swept areas of straight and zigzag
// paths for disc and rectangle footprints; all within 0.05%.
#include "topocover/evaluation/arena_floor.h"
#include "topocover/evaluation/real_metrics.h"
#include "topocover/evaluation/swept_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace topocover {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 27.5;  // a Khepera's radius

// Within 0.05% of the closed form.
void ExpectArea(double got, double want) {
  EXPECT_NEAR(got, want, 5e-4 * want) << "relative error " << (got - want) / want;
}

Arena Box(double w, double h) {
  Arena a;
  a.min_mm = {0, 0};
  a.max_mm = {w, h};
  return a;
}

// A regular polygon of `sides` zero-thickness walls of circumradius `radius`, in a
// square box around it (the corners outside the polygon are floor nobody inside it
// reaches).
Arena RoundArena(double radius, int sides) {
  Arena a = Box(2 * radius + 100, 2 * radius + 100);
  const Point2d c{radius + 50, radius + 50};
  for (int k = 0; k < sides; ++k) {
    const double t0 = 2 * kPi * k / sides, t1 = 2 * kPi * (k + 1) / sides;
    a.walls.push_back({{c.x + radius * std::cos(t0), c.y + radius * std::sin(t0)},
                       {c.x + radius * std::cos(t1), c.y + radius * std::sin(t1)},
                       0});
  }
  return a;
}

// Area of the regular polygon of `sides` with apothem `apothem`.
double PolygonArea(double apothem, int sides) {
  return sides * apothem * apothem * std::tan(kPi / sides);
}

ArenaFloor Build(const Arena& arena, const Point2d& start) {
  Result<ArenaFloor> f = BuildArenaFloor(arena, 2 * kR);
  EXPECT_TRUE(f.ok()) << f.error().ToString();
  EXPECT_TRUE(RestrictToReachable(&*f, start));
  return *f;
}

TEST(FloorGeometry, ARectangleLosesOnlyItsFourCorners) {
  // The body reaches every point but the corners' (1 - pi/4) r^2.
  const ArenaFloor f = Build(Box(660, 440), {100, 100});
  ExpectArea(f.coverable.AreaMm2(), 660 * 440 - (4 - kPi) * kR * kR);
  ExpectArea(f.centres.AreaMm2(), (660 - 2 * kR) * (440 - 2 * kR));
}

TEST(FloorGeometry, ARoundArenaIsCoverableToItsWallAndNotBeyond) {
  // A 360-gon of circumradius 430 mm: the coverable floor is the polygon shrunk by r
  // and grown back (its corners rounded), and the box's corners outside the wall drop
  // out once restricted to the start.
  const int sides = 360;
  const double radius = 430, apothem = radius * std::cos(kPi / sides);
  const ArenaFloor f = Build(RoundArena(radius, sides), {480, 480});
  const double inner = apothem - kR;
  const double want = PolygonArea(inner, sides) +
                      2 * sides * inner * std::tan(kPi / sides) * kR + kPi * kR * kR;
  ExpectArea(f.coverable.AreaMm2(), want);
  // And so, to 0.05%, the disc's pi R^2.
  ExpectArea(f.coverable.AreaMm2(), kPi * radius * radius);
}

TEST(FloorGeometry, AnAnnulusIsTheRingLessTheCylinder) {
  Arena a = RoundArena(430, 360);
  a.discs.push_back({{480, 480}, 120});
  const ArenaFloor f = Build(a, {480, 100});
  ExpectArea(f.coverable.AreaMm2(), kPi * (430.0 * 430.0 - 120.0 * 120.0));
}

TEST(FloorGeometry, AnLShapeLosesItsFiveConvexCornersAndKeepsTheReflexOne) {
  // 600 x 600 with the north-east quarter walled off by two zero-thickness walls.
  Arena a = Box(600, 600);
  a.walls.push_back({{300, 600}, {300, 300}, 0});
  a.walls.push_back({{300, 300}, {600, 300}, 0});
  const ArenaFloor l = Build(a, {60, 60});
  ExpectArea(l.coverable.AreaMm2(), 0.75 * 600 * 600 - 5 * (1 - kPi / 4) * kR * kR);
  // The quarter is a room of its own: a square's four corners.
  const ArenaFloor room = Build(a, {450, 450});
  ExpectArea(room.coverable.AreaMm2(), 300 * 300 - (4 - kPi) * kR * kR);
  // A start more than a radius from where the body fits (outside the arena) is
  // refused and changes nothing.
  Result<ArenaFloor> f = BuildArenaFloor(a, 2 * kR);
  ASSERT_TRUE(f.ok());
  const double all = f->coverable.AreaMm2();
  EXPECT_FALSE(RestrictToReachable(&*f, {-40, 300}));
  EXPECT_DOUBLE_EQ(f->coverable.AreaMm2(), all);
}

TEST(FloorGeometry, ACylinderTakesOnlyItsOwnArea) {
  Arena a = Box(600, 600);
  a.discs.push_back({{420, 200}, 40});
  const ArenaFloor f = Build(a, {60, 60});
  ExpectArea(f.coverable.AreaMm2(), 600 * 600 - (4 - kPi) * kR * kR - kPi * 40 * 40);
}

TEST(FloorGeometry, AThickWallTakesItsBodyAndAThinOneNoFloor) {
  // A free-standing wall along x from 200 to 400 at y = 300, in a 600 x 600 box.
  Arena thin = Box(600, 600);
  thin.walls.push_back({{200, 300}, {400, 300}, 0});
  const ArenaFloor t = Build(thin, {60, 60});
  ExpectArea(t.coverable.AreaMm2(), 600 * 600 - (4 - kPi) * kR * kR);
  // 10 mm thick: a 210 x 10 mm body (square ends); the floor around a convex body is
  // all reachable.
  Arena thick = thin;
  thick.walls[0].thickness_mm = 10;
  const ArenaFloor k = Build(thick, {60, 60});
  ExpectArea(k.coverable.AreaMm2(), 600 * 600 - (4 - kPi) * kR * kR - 210 * 10);
  ExpectArea(k.free.AreaMm2(), 600 * 600 - 210 * 10);
}

TEST(FloorGeometry, ADiscSweepsACapsuleAlongAStraightPath) {
  std::vector<std::optional<Point2d>> path;
  for (double x = 100; x <= 400; x += 0.7) path.push_back(Point2d{x, 150});
  const double end = path.back()->x;
  Footprint disc;
  disc.diameter_mm = 2 * kR;
  ExpectArea(SweptRegion(path, disc, 0.001).AreaMm2(),
             (end - 100) * 2 * kR + kPi * kR * kR);
}

TEST(FloorGeometry, ALostStretchBreaksTheSweep) {
  std::vector<std::optional<Point2d>> path = {Point2d{100, 100}, Point2d{200, 100},
                                              std::nullopt, Point2d{300, 300},
                                              Point2d{300, 400}};
  Footprint disc;
  disc.diameter_mm = 2 * kR;
  ExpectArea(SweptRegion(path, disc, 0.001).AreaMm2(),
             2 * (100 * 2 * kR + kPi * kR * kR));
}

// A boustrophedon of `strips` strips `dx` apart from y0 to y1, joined alternately at
// the top and the bottom, sampled every `step` mm.
std::vector<std::optional<Point2d>> Zigzag(double x0, double y0, double y1, double dx,
                                           int strips, double step, double* length) {
  std::vector<std::optional<Point2d>> path;
  *length = 0;
  for (int s = 0; s < strips; ++s) {
    const double x = x0 + s * dx;
    const bool up = s % 2 == 0;
    const int n = static_cast<int>(std::ceil((y1 - y0) / step));
    for (int k = 0; k <= n; ++k) {
      const double t = (y1 - y0) * k / n;
      path.push_back(Point2d{x, up ? y0 + t : y1 - t});
    }
    *length += y1 - y0;
    if (s + 1 < strips) *length += dx;
  }
  return path;
}

TEST(FloorGeometry, AZigzagOfTouchingStripsSweepsItsClosedForm) {
  // Strips 2r apart: the bands, each join's cap (2 r^2 + pi r^2 / 2) and the two
  // free ends' half discs.
  const int n = 10;
  double length = 0;
  const auto path = Zigzag(100, 100, 500, 2 * kR, n, 3.0, &length);
  Footprint disc;
  disc.diameter_mm = 2 * kR;
  const double want =
      n * 2 * kR * 400 + (n - 1) * (2 * kR * kR + kPi * kR * kR / 2) + kPi * kR * kR;
  ExpectArea(SweptRegion(path, disc, 0.001).AreaMm2(), want);
}

TEST(FloorGeometry, ARectangleSweepsItsLengthPlusThePathAlongTheMotion) {
  Footprint tool;
  tool.shape = Footprint::Shape::kRectangle;
  tool.width_mm = 30;
  tool.length_mm = 55;
  std::vector<std::optional<Point2d>> east, north;
  for (double x = 100; x <= 400; x += 5) east.push_back(Point2d{x, 150});
  for (double y = 50; y <= 250; y += 5) north.push_back(Point2d{300, y});
  ExpectArea(SweptRegion(east, tool, 0.001).AreaMm2(), (300 + 55) * 30);
  const FloorRegion up = SweptRegion(north, tool, 0.001);
  ExpectArea(up.AreaMm2(), (200 + 55) * 30);
  EXPECT_TRUE(up.Covers({310, 150}));
  EXPECT_FALSE(up.Covers({320, 150}));  // 20 mm aside of a 30 mm wide tool
}

TEST(FloorGeometry, APerfectZigzagOfARectangleGivesCAndLFromTheirClosedForms) {
  // 12 strips of 55 mm in a 660 x 440 box, the strips' lines r from the walls.
  const ArenaFloor f = Build(Box(660, 440), {kR, kR});
  double length = 0;
  const auto path = Zigzag(kR, kR, 440 - kR, 2 * kR, 12, 2.0, &length);
  Footprint disc;
  disc.diameter_mm = 2 * kR;
  const RealRunMetrics m =
      ComputeRealRunMetrics(f, SweptRegion(path, disc, 0.001), length, 2 * kR);
  const double coverable = 660 * 440 - (4 - kPi) * kR * kR;
  // What the strips sweep (the closed form above) is all inside the coverable floor;
  // what they leave are the cusps beside each join, (1 - pi/4) r^2 on either side.
  const double swept = 12 * 2 * kR * (440 - 2 * kR) +
                       11 * (2 * kR * kR + kPi * kR * kR / 2) + kPi * kR * kR;
  EXPECT_NEAR(m.metrics.coverage, swept / coverable, 5e-4);
  ExpectArea(m.coverable_mm2, coverable);
  ExpectArea(m.metrics.minimal_path_length, coverable / 55.0);
  ASSERT_TRUE(m.metrics.l.has_value());
  EXPECT_NEAR(*m.metrics.l, length / (m.covered_mm2 / 55.0), 1e-9);
}

TEST(FloorGeometry, TheResultDoesNotDependOnTheArcTolerance) {
  Arena a = RoundArena(430, 360);
  a.discs.push_back({{300, 500}, 50});
  FloorGeometryOptions coarse, fine;
  coarse.arc_tolerance_mm = 0.01;
  fine.arc_tolerance_mm = 0.0005;
  Result<ArenaFloor> c = BuildArenaFloor(a, 2 * kR, coarse);
  Result<ArenaFloor> d = BuildArenaFloor(a, 2 * kR, fine);
  ASSERT_TRUE(c.ok() && d.ok());
  ASSERT_TRUE(RestrictToReachable(&*c, {480, 100}));
  ASSERT_TRUE(RestrictToReachable(&*d, {480, 100}));
  ExpectArea(c->coverable.AreaMm2(), d->coverable.AreaMm2());
}

TEST(FloorGeometry, TheRasterIsADrawingOfTheRegion) {
  const ArenaFloor f = Build(Box(660, 440), {100, 100});
  for (double mm : {2.0, 1.0, 0.5}) {
    Result<ArenaRaster> r = DrawArena(f, mm);
    ASSERT_TRUE(r.ok());
    const double area = cv::countNonZero(r->coverable) * mm * mm;
    EXPECT_NEAR(area, f.coverable.AreaMm2(), 0.002 * area) << mm << " mm per pixel";
  }
  EXPECT_FALSE(DrawArena(f, 0.01).ok());  // 2.9 gigapixels
}

TEST(FloorGeometry, TheUncoveredFloorIsBandedByItsDistanceFromTheWall) {
  // A round arena of radius 430 mm covered but for a ring 30 mm wide along its wall:
  // the bands are rings, pi (R_out^2 - R_in^2) each, and nothing is farther in.
  const ArenaFloor f = Build(RoundArena(430, 360), {480, 480});
  const FloorRegion covered = FloorRegion::Disc({480, 480}, 400, 0.001);
  // To 0.2%: the wall is a 360-gon, its edge up to 0.016 mm inside the circle, and
  // the disc of 400 mm bulges past the band's inner 360-gon by as much.
  const auto ring = [](double out, double in) { return kPi * (out * out - in * in); };
  const auto near = [](double got, double want) { EXPECT_NEAR(got, want, 2e-3 * want); };
  const std::vector<UncoveredBand> b = UncoveredByEdgeDistance(f, covered).value();
  ASSERT_EQ(b.size(), 4u);
  near(b[0].area_mm2, ring(430, 425));
  near(b[1].area_mm2, ring(425, 415));
  near(b[2].area_mm2, ring(415, 400));
  EXPECT_LT(b[3].area_mm2, 1.0);
  EXPECT_EQ(b[3].from_mm, 30.0);
  EXPECT_FALSE(std::isfinite(b[3].to_mm));
  // Covered to 350 mm: the band beyond 30 mm is the ring from 400 mm in.
  const auto deeper =
      UncoveredByEdgeDistance(f, FloorRegion::Disc({480, 480}, 350, 0.001)).value();
  near(deeper[3].area_mm2, ring(400, 350));
}

TEST(FloorGeometry, TheBandsBoundsMustBePositiveAndIncrease) {
  const ArenaFloor f = Build(RoundArena(430, 360), {480, 480});
  const FloorRegion covered = FloorRegion::Disc({480, 480}, 400, 0.001);
  EXPECT_EQ(UncoveredByEdgeDistance(f, covered, {10.0}).value().size(), 2u);
  EXPECT_EQ(UncoveredByEdgeDistance(f, covered, {}).value().size(), 1u);
  for (const std::vector<double>& bad : std::vector<std::vector<double>>{
           {0.0}, {-5.0}, {5.0, 5.0}, {15.0, 5.0}, {5.0, NAN}, {5.0, INFINITY}}) {
    const auto b = UncoveredByEdgeDistance(f, covered, bad);
    ASSERT_FALSE(b.ok()) << bad.size() << " bounds, the last " << bad.back();
    EXPECT_NE(b.error().ToString().find("band bound"), std::string::npos);
  }
}

TEST(FloorGeometry, OptionsAreChecked) {
  std::string why;
  FloorGeometryOptions o;
  o.arc_tolerance_mm = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_FALSE(BuildArenaFloor(Box(100, 100), 0).ok());
  EXPECT_FALSE(BuildArenaFloor(Box(100, 100), NAN).ok());
}

}  // namespace
}  // namespace topocover
