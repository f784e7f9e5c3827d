// topocover floor-oracle: the known-map boustrophedon on an arena (floor_oracle.h),
// with its C and L computed as `topocover metrics` computes a trial's.
#include "topocover/core/coverage_goal.h"
#include "topocover/core/json_text.h"
#include "topocover/evaluation/evaluate_path.h"
#include "topocover/evaluation/floor_oracle.h"
#include "topocover/vision/image_file.h"
#include "topocover/vision/renderer.h"

#include "arena_flags.h"
#include "cli.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct OracleArgs {
  ArenaFlags arena;
  double diameter_mm = 55.0;
  std::vector<double> angles_deg{90.0};
  FloorOracleOptions oracle;
  CoverageGoal goal;
  double speed_mm_s = 40.0;
  std::string truth_out, out;
  bool json = false;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover floor-oracle: " << m << "\n";
  return code;
}

struct Tried {
  double angle_deg = 0;
  FloorOraclePlan plan;
  PathRunEvaluation evaluation;
};

nlohmann::json ToJson(const Tried& t, const CoverageGoal& goal) {
  const PathMetrics& m = t.evaluation.metrics.metrics;
  return {
      {"strip_angle_deg", t.angle_deg},
      {"C", m.coverage},
      {"L", m.l ? nlohmann::json(*m.l) : nlohmann::json()},
      {"meets_goal", goal.MetBy(m.coverage, m.l)},
      {"path_length_mm", t.evaluation.path_length_mm},
      {"strips", t.plan.strips},
      {"strip_mm", t.plan.strip_mm},
      {"join_mm", t.plan.join_mm},
      {"perimeter_mm", t.plan.perimeter_mm},
      {"contour_joins", t.plan.contour_joins},
      {"straight_joins", t.plan.straight_joins},
      {"planned_travels", t.plan.planned_travels},
      {"unreached_strips", t.plan.unreached_strips},
      {"unreached_rings", t.plan.unreached_rings},
      {"uncovered_by_wall_distance", UncoveredBandsJson(t.evaluation.uncovered_bands)}};
}

// The better of two: meeting the goal first, then the higher C, then the shorter L.
bool Better(const Tried& a, const Tried& b, const CoverageGoal& goal) {
  const PathMetrics &x = a.evaluation.metrics.metrics, &y = b.evaluation.metrics.metrics;
  const double lx = x.l.value_or(HUGE_VAL), ly = y.l.value_or(HUGE_VAL);
  const bool gx = goal.MetBy(x.coverage, x.l), gy = goal.MetBy(y.coverage, y.l);
  if (gx != gy) return gx;
  if (std::abs(x.coverage - y.coverage) > 1e-9) return x.coverage > y.coverage;
  return lx < ly;
}

// The path's times at a constant speed along it (the truth CSV's, and C(t)'s).
std::vector<double> TimesAlong(const std::vector<Point2d>& path, double speed_mm_s) {
  std::vector<double> t;
  t.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i)
    t.push_back(i == 0 ? 0.0 : t.back() + Distance(path[i - 1], path[i]) / speed_mm_s);
  return t;
}

PathRunInputs OracleInputs(const FloorOraclePlan& plan, double speed_mm_s) {
  PathRunInputs in;
  in.path_source = "floor oracle";
  in.path_kind = "truth";
  for (const Point2d& p : plan.path_mm) in.path_mm.push_back(p);
  in.times_s = TimesAlong(plan.path_mm, speed_mm_s);
  return in;
}

int RunOracle(const OracleArgs& a) {
  std::string why;
  if (!a.oracle.IsValid(&why)) return Fail(kExitBadInput, why);
  if (!a.goal.IsValid(&why))
    return Fail(kExitBadInput, "--goal-coverage/--goal-l: " + why);
  Result<ArenaFloor> floor = ArenaFloorFrom(a.arena, a.diameter_mm);
  if (!floor) return Fail(kExitBadInput, "--arena: " + floor.error().ToString());
  if (!floor->arena.start)
    return Fail(kExitBadInput, "--arena: " + a.arena.file + " names no start pose");
  const Point2d start{floor->arena.start->x, floor->arena.start->y};
  // Swept and measured as `metrics --robot-diameter-mm D --dx-mm D` would: the body
  // the plan kept off the walls, strips of ||Pm|| as wide.
  PathRunOptions measure;
  measure.footprint.diameter_mm = a.diameter_mm;
  measure.dx_mm = a.diameter_mm;
  // Each direction is measured alone (C, L, the bands); the pictures are drawn for the
  // one kept.
  PathRunOptions measure_only = measure;
  measure_only.pictures = false;
  std::vector<Tried> tried;
  for (double angle : a.angles_deg) {
    FloorOracleOptions o = a.oracle;
    o.strip_angle_deg = angle;
    Result<FloorOraclePlan> plan = PlanFloorOracle(*floor, start, o);
    if (!plan)
      return Fail(kExitBadInput, "--arena " + a.arena.file + ": " + plan.error().message);
    Result<PathRunEvaluation> e = EvaluatePathRun(
        *floor, a.arena.file, OracleInputs(*plan, a.speed_mm_s), measure_only);
    if (!e) return Fail(kExitBadInput, e.error().ToString());
    tried.push_back({angle, std::move(*plan), std::move(*e)});
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < tried.size(); ++i)
    if (Better(tried[i], tried[best], a.goal)) best = i;
  const Tried& b = tried[best];
  // The kept path with its times, for the truth CSV and the pictures.
  const PathRunInputs kept = OracleInputs(b.plan, a.speed_mm_s);
  if (!a.truth_out.empty()) {
    std::vector<TruthPose> truth;
    const auto& p = b.plan.path_mm;
    const std::vector<double>& times = kept.times_s;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point2d& to = p[std::min(i + 1, p.size() - 1)];
      const Point2d& from = i + 1 < p.size() ? p[i] : p[i > 0 ? i - 1 : 0];
      truth.push_back(
          {times[i], p[i].x, p[i].y, std::atan2(to.y - from.y, to.x - from.x)});
    }
    if (const auto dir = std::filesystem::path(a.truth_out).parent_path(); !dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
    }
    if (Status w = WriteTruthCsv(a.truth_out, truth); !w)
      return Fail(kExitFailure, w.error().ToString());
  }
  if (!a.out.empty()) {
    Result<PathRunEvaluation> pictured =
        EvaluatePathRun(*floor, a.arena.file, kept, measure);
    if (!pictured) return Fail(kExitBadInput, pictured.error().ToString());
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    const std::string png =
        (std::filesystem::path(a.out) / "path_composite.png").string();
    if (Status w = WriteImageFile(png, pictured->composite); !w)
      return Fail(kExitFailure, w.error().ToString());
  }
  if (a.json) {
    nlohmann::json j = ToJson(b, a.goal);
    j["goal"] = {{"C", a.goal.min_coverage}, {"L", a.goal.max_l}};
    j["arena"] = a.arena.file;
    j["gap_mm"] = a.oracle.gap_mm;
    j["perimeter_first"] = a.oracle.perimeter_first;
    j["tried"] = nlohmann::json::array();
    for (const Tried& t : tried) j["tried"].push_back(ToJson(t, a.goal));
    std::cout << JsonText(j, 2) << "\n";
  } else {
    for (const Tried& t : tried) {
      const PathMetrics& m = t.evaluation.metrics.metrics;
      std::cout << "strips at " << t.angle_deg << " deg: C " << m.coverage << ", L "
                << m.l.value_or(HUGE_VAL) << ", " << t.plan.strips << " strips, "
                << t.plan.contour_joins << " joins along the boundary, "
                << t.plan.straight_joins << " straight, " << t.plan.planned_travels
                << " planned travels\n";
    }
    if (tried.size() > 1) std::cout << "best: " << b.angle_deg << " deg\n";
  }
  return kExitOk;
}

}  // namespace

Runner AddOracleCommand(CLI::App& app) {
  auto a = std::make_shared<OracleArgs>();
  CLI::App* cmd = app.add_subcommand(
      "floor-oracle",
      "The known-map boustrophedon on an arena (strips touching the walls, joined along "
      "them): its C and L as `metrics` computes a trial's, a reference for the "
      "controller's (docs/khepera.md)");
  AddArenaFlags(cmd, &a->arena, true, "Arena in mm with a start pose");
  cmd->add_option("--robot-diameter-mm", a->diameter_mm, "The body's diameter")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--strip-angle-deg", a->angles_deg,
                  "The strips' direction, counter-clockwise from +x; several: each "
                  "tried, the best kept (meeting the goal, then C, then L)")
      ->capture_default_str()
      ->check(CLI::Range(-360.0, 360.0));
  cmd->add_option("--strip-step-mm", a->oracle.strip_step_mm,
                  "Between strips (0: the body's diameter)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--gap-mm", a->oracle.gap_mm, "Kept between the body and every surface")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--contour-ratio", a->oracle.contour_ratio,
                  "A join follows the boundary when at most this many times the "
                  "shortest way")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  cmd->add_option("--travel-mm-per-px", a->oracle.travel_mm_per_px,
                  "The travel planner's raster")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 20.0));
  cmd->add_option("--goal-coverage", a->goal.min_coverage,
                  "The goal's least C (a fraction), by which directions are ranked")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--goal-l", a->goal.max_l, "The goal's greatest L")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--speed-mm-s", a->speed_mm_s,
                  "The constant speed the path's times are given at (the truth CSV's)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10000.0));
  cmd->add_flag("--perimeter-first", a->oracle.perimeter_first,
                "Before the strips, once round the outline and every obstacle");
  cmd->add_option("--truth-out", a->truth_out,
                  "The best path as a truth CSV (t_s, x_mm, y_mm, theta_rad), for "
                  "`metrics --truth` or `render`");
  cmd->add_option("--out", a->out, "Folder for the best path's path_composite.png");
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  return [a]() { return RunOracle(*a); };
}

}  // namespace topocover::cli
