// The known-map boustrophedon on a continuous floor: closed forms on a rectangle, the
// body kept off every surface, strip ends at walls at an angle.
#include "topocover/evaluation/floor_oracle.h"

#include "topocover/environment/environment_format.h"
#include "topocover/environment/random_arena.h"
#include "topocover/evaluation/real_metrics.h"
#include "topocover/evaluation/swept_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace topocover {
namespace {

constexpr double kR = 27.5;  // the 55 mm body's radius
// What a round body leaves between two strip ends that touch a wall side by side,
// on either side of the point where they meet: a square's corner less a quarter disc.
constexpr double kCuspMm2 = (1.0 - std::numbers::pi / 4.0) * kR * kR;

ArenaFloor FloorOf(const std::string& text) {
  Result<Environment> env = ParseEnvironment(text, "arena.env");
  EXPECT_TRUE(env.ok()) << env.error().ToString();
  Result<Arena> arena = ArenaFromEnvironment(*env);
  EXPECT_TRUE(arena.ok()) << arena.error().ToString();
  Result<ArenaFloor> f = BuildArenaFloor(*arena, 2 * kR);
  EXPECT_TRUE(f.ok()) << f.error().ToString();
  return *f;
}

double Length(const std::vector<Point2d>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += Distance(p[i - 1], p[i]);
  return l;
}

RealRunMetrics MetricsOf(ArenaFloor f, const std::vector<Point2d>& path) {
  EXPECT_TRUE(RestrictToReachable(&f, path.front()));
  std::vector<std::optional<Point2d>> p(path.begin(), path.end());
  return ComputeRealRunMetrics(f, SweptRegion(p, Footprint{}, 0.001), Length(path), 55.0);
}

// A W x H rectangle swept by n strips of its length, touching its walls, joined along
// them: coverable is the rectangle less its four corners' cusps, uncovered the two
// cusps beside each of the n - 1 joins' other ends.
struct RectangleZigzag {
  double w, h;
  int n;
  double C() const {
    const double coverable = w * h - 4 * kCuspMm2;
    return 1.0 - 2 * (n - 1) * kCuspMm2 / coverable;
  }
  double L(double strip_length, double join_length) const {
    const double pm = (w * h - 4 * kCuspMm2) / 55.0;
    return (n * strip_length + (n - 1) * join_length) / (C() * pm);
  }
};

// The oracle on a 660 x 440 mm room, touching its walls, from its south-west corner.
struct RectangleRun {
  ArenaFloor floor = FloorOf("units mm\nsize 660 440\nstart 27.5 27.5 N\n");
  FloorOraclePlan plan;
  RealRunMetrics metrics;
};
RectangleRun RunOnRectangle(double strip_angle_deg, bool perimeter_first) {
  RectangleRun r;
  FloorOracleOptions o;
  o.gap_mm = 0;
  o.strip_angle_deg = strip_angle_deg;
  o.perimeter_first = perimeter_first;
  Result<FloorOraclePlan> plan = PlanFloorOracle(r.floor, {kR, kR}, o);
  EXPECT_TRUE(plan.ok()) << plan.error().ToString();
  if (!plan.ok()) return r;
  r.plan = *plan;
  r.metrics = MetricsOf(r.floor, r.plan.path_mm);
  return r;
}

TEST(FloorOracle, ARectangleIsAZigzagOfStripsTouchingItsWalls) {
  const RectangleRun r = RunOnRectangle(90, false);
  // 660 mm across: strip centres from 27.5 to 632.5, 55 mm apart, 12 strips.
  EXPECT_EQ(r.plan.strips, 12);
  EXPECT_EQ(r.plan.contour_joins, 11);
  EXPECT_NEAR(r.plan.strip_mm, 12 * (440 - 2 * kR), 0.1);
  EXPECT_NEAR(r.plan.join_mm, 11 * 55.0, 0.1);
  const RectangleZigzag z{660, 440, 12};
  EXPECT_NEAR(r.metrics.metrics.coverage, z.C(), 2e-4);  // 0.98768
  EXPECT_NEAR(*r.metrics.metrics.l, z.L(440 - 2 * kR, 55.0), 2e-4);
}

TEST(FloorOracle, StripsAcrossTheRectangleAreFewerAndLeaveFewerCusps) {
  const RectangleRun r = RunOnRectangle(0, false);
  EXPECT_EQ(r.plan.strips, 8);
  const RectangleZigzag z{440, 660, 8};
  EXPECT_NEAR(r.metrics.metrics.coverage, z.C(), 2e-4);  // 0.99216
  EXPECT_NEAR(*r.metrics.metrics.l, z.L(660 - 2 * kR, 55.0), 2e-4);
}

TEST(FloorOracle, APerimeterFirstSweepsTheCuspsTheZigzagLeaves) {
  const RectangleRun r = RunOnRectangle(90, true);
  // Once round the centres' rectangle, 605 x 385 mm, from its corner at the start.
  EXPECT_NEAR(r.plan.perimeter_mm, 2 * (605 + 385), 0.1);
  EXPECT_EQ(r.plan.strips, 12);
  EXPECT_NEAR(r.metrics.metrics.coverage, 1.0, 1e-4);  // every cusp lies along a wall
}

TEST(FloorOracle, TheGapIsKeptFromEveryWallAndDisc) {
  const ArenaFloor f = FloorOf(
      "units mm\nsize 600 600\nline 150 380 260 380\nline 260 380 260 450\n"
      "line 260 450 150 450\nline 150 450 150 380\ncircle 420 200 40\n"
      "start 60 60 N\n");
  FloorOracleOptions o;
  o.gap_mm = 3;
  Result<FloorOraclePlan> plan = PlanFloorOracle(f, {60, 60}, o);
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  // Every point of the path, every millimetre along it: the body clear of every
  // surface by the gap, less what the travel raster allows (0.75 of its 2 mm pixel).
  const FloorRegion clear = f.centres.Buffer(-(o.gap_mm - 1.5 - 1e-3), 0.001);
  const auto& p = plan->path_mm;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double l = Distance(p[i - 1], p[i]);
    for (double t = 0; t <= l; t += 1.0) {
      const Point2d q{p[i - 1].x + (p[i].x - p[i - 1].x) * t / l,
                      p[i - 1].y + (p[i].y - p[i - 1].y) * t / l};
      ASSERT_TRUE(clear.Covers(q)) << "at " << q.x << ", " << q.y;
    }
  }
  // The box and the disc split strips: more chords than the room's 11 columns, each
  // driven, and the floor round both reached.
  EXPECT_GT(plan->strips, 11);
  const RealRunMetrics m = MetricsOf(f, p);
  EXPECT_GT(m.metrics.coverage, 0.94);
}

TEST(FloorOracle, StripEndsTouchAWallAtAnAngle) {
  // A regular hexagon with two sides along x: the strips (along y) end on the four
  // sides at 60 degrees to them.
  const ArenaFloor f = FloorOf(
      "units mm\nsize 700 620\nline 150 10 450 10\nline 450 10 600 269.8\n"
      "line 600 269.8 450 529.6\nline 450 529.6 150 529.6\nline 150 529.6 0 269.8\n"
      "line 0 269.8 150 10\nstart 300 270 N\n");
  FloorOracleOptions o;
  o.gap_mm = 3;
  Result<FloorOraclePlan> plan = PlanFloorOracle(f, {300, 270}, o);
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  EXPECT_GT(plan->contour_joins, plan->strips / 2);
  // Every vertex of the path lies in the space and so at least r + gap from every
  // wall (to 0.01 mm: a chord's ends are read off a strip 0.01 mm wide); strip ends
  // lie on its boundary: r + gap from the nearest wall, whatever its angle.
  int at_boundary = 0;
  for (const Point2d& q : plan->path_mm) {
    const double d = f.centres.Buffer(-o.gap_mm + 0.01, 0.001).DistanceTo(q);
    EXPECT_EQ(d, 0.0) << q.x << ", " << q.y;
    if (f.centres.Buffer(-o.gap_mm - 0.05, 0.001).DistanceTo(q) > 0) ++at_boundary;
  }
  EXPECT_GE(at_boundary, 2 * plan->strips);
  const RealRunMetrics m = MetricsOf(f, plan->path_mm);
  EXPECT_GT(m.metrics.coverage, 0.9);
}

TEST(FloorOracle, EveryStripDirectionOnARoomWithBoxesIsPlannedAndSwept) {
  // Generated arena 27 (a room with boxes at angles): at 120 degrees the path's
  // sweep is one GEOS's overlay gives up on unless its parts are made valid first.
  const RandomArena r = MakeRandomArena(27);
  Result<Arena> arena = ArenaFromEnvironment(r.env);
  ASSERT_TRUE(arena.ok()) << arena.error().ToString();
  Result<ArenaFloor> f = BuildArenaFloor(*arena, 2 * kR);
  ASSERT_TRUE(f.ok()) << f.error().ToString();
  const Point2d start{arena->start->x, arena->start->y};
  for (double angle = 0; angle < 180; angle += 15) {
    FloorOracleOptions o;
    o.strip_angle_deg = angle;
    Result<FloorOraclePlan> plan = PlanFloorOracle(*f, start, o);
    ASSERT_TRUE(plan.ok()) << plan.error().ToString();
    const RealRunMetrics m = MetricsOf(*f, plan->path_mm);
    EXPECT_GT(m.metrics.coverage, 0.85) << angle << " degrees";
    EXPECT_LT(*m.metrics.l, 1.4) << angle << " degrees";
  }
}

TEST(FloorOracle, ItsSweepAtAnyAngleIsMeasuredToTheWallsToo) {
  // The embedded arena (datasets/arenas/khepera_box_cylinder.env, its origin at the
  // centre) touching its walls: at 60 and 105 degrees the path's sweep is one GEOS's
  // exact difference gives up on unless its operands are made valid first.
  ArenaFloor f = FloorOf(
      "units mm\nsize 600 600\norigin -300 -300\nline 150 380 260 380\n"
      "line 260 380 260 450\nline 260 450 150 450\nline 150 450 150 380\n"
      "circle 420 200 40\nstart 60 60 N\n");
  const Point2d start{-240, -240};
  ASSERT_TRUE(RestrictToReachable(&f, start));
  for (double angle : {60.0, 105.0}) {
    FloorOracleOptions o;
    o.gap_mm = 0;
    o.strip_angle_deg = angle;
    Result<FloorOraclePlan> plan = PlanFloorOracle(f, start, o);
    ASSERT_TRUE(plan.ok()) << plan.error().ToString();
    std::vector<std::optional<Point2d>> p(plan->path_mm.begin(), plan->path_mm.end());
    const FloorRegion swept = SweptRegion(p, Footprint{}, 0.001);
    double uncovered = 0;
    const std::vector<UncoveredBand> bands = UncoveredByEdgeDistance(f, swept).value();
    for (const UncoveredBand& b : bands) uncovered += b.area_mm2;
    const double covered = swept.Intersection(f.coverable).AreaMm2();
    EXPECT_NEAR(uncovered, f.coverable.AreaMm2() - covered, 1.0) << angle << " degrees";
    EXPECT_GT(covered, 0.9 * f.coverable.AreaMm2()) << angle << " degrees";
  }
}

TEST(FloorOracle, BadOptionsAndABodyThatDoesNotFitAreErrors) {
  const ArenaFloor f = FloorOf("units mm\nsize 600 600\nstart 60 60 N\n");
  FloorOracleOptions o;
  o.contour_ratio = 0.5;
  EXPECT_FALSE(PlanFloorOracle(f, {60, 60}, o).ok());
  o = {};
  o.gap_mm = 300;
  EXPECT_FALSE(PlanFloorOracle(f, {60, 60}, o).ok());
  EXPECT_FALSE(PlanFloorOracle(f, {-200, 60}, {}).ok());  // outside the arena
  o.gap_mm = 40;  // the start 53 mm from where the body keeps 40 mm from the walls
  EXPECT_FALSE(PlanFloorOracle(f, {30, 30}, o).ok());
  EXPECT_TRUE(PlanFloorOracle(f, {60, 60}, o).ok());  // 11 mm from it
}

}  // namespace
}  // namespace topocover
