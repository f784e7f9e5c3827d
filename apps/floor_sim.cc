#include "floor_sim.h"

#include "topocover/core/json_text.h"
#include "topocover/core/text_file.h"
#include "topocover/environment/arena.h"
#include "topocover/environment/environment_format.h"
#include "topocover/evaluation/arena_floor.h"
#include "topocover/evaluation/evaluate_path.h"
#include "topocover/gridworld/world_source.h"
#include "topocover/report/html.h"
#include "topocover/vision/image_file.h"

#include "khepera_trial.h"
#include "run_json.h"
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <numbers>
#include <variant>

namespace topocover::cli {
namespace {

// The trace for the viewer: the odometry's map cell and heading after each step.
class FloorSimObserver final : public RunObserver {
 public:
  FloorSimObserver(const TopologicalCoverage& controller,
                   const floorsim::FloorRobot& robot, double dx)
      : controller_(controller), robot_(robot), dx_(dx) {
    Record(0);
  }
  void AfterStep(PlannerStatus) override { Record(++steps_); }
  const std::vector<TraceEntry>& trace() const { return trace_; }

 private:
  void Record(long long step) {
    trace_.push_back(TraceEntryAt(controller_, robot_.Odometry(), dx_, step));
  }
  const TopologicalCoverage& controller_;
  const floorsim::FloorRobot& robot_;
  double dx_;
  long long steps_ = 0;
  std::vector<TraceEntry> trace_;
};

// `env` in millimetres: as it is, or a cell environment scaled by `cell_mm`.
Result<Environment> InMillimetres(Environment env, std::optional<double> cell_mm,
                                  const std::string& source) {
  if (env.unit == LengthUnit::kMillimetres) {
    if (cell_mm)
      return Error{"--cell-mm: the environment is in millimetres already", source};
    return env;
  }
  if (!cell_mm)
    return Error{
        "the environment is in cells: give --cell-mm (55: a Khepera's body a cell)",
        source};
  const double k = *cell_mm;
  env.unit = LengthUnit::kMillimetres;
  env.width *= k;
  env.height *= k;
  for (Shape& shape : env.shapes) {
    if (auto* l = std::get_if<LineShape>(&shape)) {
      *l = {l->x0 * k, l->y0 * k, l->x1 * k, l->y1 * k};
    } else if (auto* c = std::get_if<CircleShape>(&shape)) {
      *c = {c->cx * k, c->cy * k, c->r * k};
    }
  }
  if (env.start) {
    env.start->x = (std::floor(env.start->x) + 0.5) * k;
    env.start->y = (std::floor(env.start->y) + 0.5) * k;
  }
  if (env.origin) env.origin = Point2d{env.origin->x * k, env.origin->y * k};
  if (env.wall) *env.wall *= k;
  return env;
}

bool IsMapFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".pgm" || ext == ".yaml" || ext == ".yml";
}

// A map's obstacle cells (and its border cells, as GridWorld has them) as walls in
// millimetres: every edge between a free cell and an obstacle cell, runs along a row
// or a column joined into one line; the grid's outline is the arena's.
Environment EnvironmentFromMap(const WorldMap& map, double cell_mm) {
  const Grid<std::uint8_t>& g = map.obstacle;
  const int w = g.width(), h = g.height();
  // The border cells count as obstacles, as GridWorld has them.
  auto blocked = [&](int x, int y) {
    return x <= 0 || y <= 0 || x >= w - 1 || y >= h - 1 || g(x, y) != 0;
  };
  Environment env;
  env.unit = LengthUnit::kMillimetres;
  env.width = w * cell_mm;
  env.height = h * cell_mm;
  env.source = map.source;
  auto add = [&](double x0, double y0, double x1, double y1) {
    env.shapes.push_back(
        LineShape{x0 * cell_mm, y0 * cell_mm, x1 * cell_mm, y1 * cell_mm});
  };
  // Between rows y - 1 and y, and between columns x - 1 and x; not on the outline.
  for (int y = 1; y < h; ++y) {
    for (int x = 0; x < w;) {
      if (blocked(x, y - 1) == blocked(x, y)) {
        ++x;
        continue;
      }
      int e = x;
      while (e < w && blocked(e, y - 1) != blocked(e, y)) ++e;
      add(x, y, e, y);
      x = e;
    }
  }
  for (int x = 1; x < w; ++x) {
    for (int y = 0; y < h;) {
      if (blocked(x - 1, y) == blocked(x, y)) {
        ++y;
        continue;
      }
      int e = y;
      while (e < h && blocked(x - 1, e) != blocked(x, e)) ++e;
      add(x, y, x, e);
      y = e;
    }
  }
  // The map's start, else GridWorld's: the southernmost, then westernmost, free cell
  // with no obstacle among its 8 neighbours. A map's outside and its walls' insides
  // are closed regions too, where a start found by the body's fit alone could fall.
  auto clear = [&](int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (blocked(x + dx, y + dy)) return false;
    return true;
  };
  std::optional<StartCell> start = map.start;
  for (int y = 1; !start && y < h - 1; ++y) {
    for (int x = 1; !start && x < w - 1; ++x) {
      if (clear(x, y)) start = StartCell{{x, y}, Heading::kNorth};
    }
  }
  if (start)
    env.start = StartSpec{(start->cell.i + 0.5) * cell_mm,
                          (start->cell.j + 0.5) * cell_mm, start->heading};
  return env;
}

// The southernmost, then westernmost, centre of a `cell_mm` cell where the body fits.
std::optional<Pose2d> FirstFreeCell(const Arena& arena, const floorsim::FloorWorld& world,
                                    double cell_mm, double body_mm) {
  for (double y = arena.min_mm.y + 0.5 * cell_mm; y < arena.max_mm.y; y += cell_mm) {
    for (double x = arena.min_mm.x + 0.5 * cell_mm; x < arena.max_mm.x; x += cell_mm) {
      if (!floorsim::Collides(world, {x, y}, 0.5 * body_mm))
        return Pose2d{x, y, HeadingAngle(Heading::kNorth)};
    }
  }
  return std::nullopt;
}

}  // namespace

bool FloorSensorOptions::IsValid(std::string* error) const {
  if (type == "laser") return laser.IsValid(error);
  if (type == "sonar") return sonar.IsValid(error);
  if (type == "ir") return ir.IsValid(error);
  if (type == "grid") return grid.IsValid(error);
  if (error) *error = "--sensor: '" + type + "' is none of laser, sonar, ir, grid";
  return false;
}

std::unique_ptr<floorsim::RangeSensorModel> MakeSensorModel(const FloorSensorOptions& o) {
  if (o.type == "laser") return std::make_unique<floorsim::LaserModel>(o.laser);
  if (o.type == "sonar") return std::make_unique<floorsim::SonarModel>(o.sonar);
  if (o.type == "grid") return std::make_unique<floorsim::IdealSectorModel>(o.grid);
  return std::make_unique<floorsim::InfraredModel>(o.ir);
}

FloorSimOptions::FloorSimOptions()
    : controller(KheperaTrialOptions{}.controller),
      motion(KheperaTrialOptions{}.motion) {}

bool FloorSimOptions::IsValid(std::string* error) const {
  if (!sensor.IsValid(error) || !robot.IsValid(error)) return false;
  if (!controller.IsValid(error) || !motion.IsValid(error)) return false;
  if (cell_mm && !(*cell_mm >= 1 && *cell_mm <= 10000)) {
    if (error) *error = "--cell-mm must be in [1, 10000]";
    return false;
  }
  if (max_steps < 1 || max_steps > 100'000'000) {
    if (error) *error = "--max-steps must be between 1 and 1e8";
    return false;
  }
  if (!(speed_mm_s > 0 && speed_mm_s <= 10000)) {
    if (error) *error = "the speed must be in (0, 10000] mm/s";
    return false;
  }
  return true;
}

Result<FloorSimResult> RunFloorSim(const FloorSimOptions& o) {
  if (std::string why; !o.IsValid(&why)) return Error{why, ""};
  Result<Environment> env = Error{"", ""};
  if (IsMapFile(o.arena_file)) {
    if (!o.cell_mm)
      return Error{"an occupancy map needs --cell-mm (55: a Khepera's body a cell)",
                   o.arena_file};
    // Read as `topocover sim --map` reads it.
    WorldSource source;
    source.map_file = o.arena_file;
    source.resolution_m = o.map_resolution_m;
    source.cell_size_m = o.map_cell_m;
    if (std::string why; !source.IsValid(&why)) return Error{why, o.arena_file};
    std::string name;
    Result<WorldMap> map = LoadWorldMap(source, &name);
    if (!map) return map.error();
    env = EnvironmentFromMap(*map, *o.cell_mm);
  } else {
    Result<Environment> loaded = LoadEnvironmentFile(o.arena_file);
    if (!loaded) return loaded.error();
    env = InMillimetres(*loaded, o.cell_mm, o.arena_file);
    if (!env) return env.error();
  }
  Result<Arena> arena = ArenaFromEnvironment(*env);
  if (!arena) return Error{arena.error().message, o.arena_file};
  const floorsim::FloorWorld world = floorsim::FloorWorldFromArena(*arena);
  if (!arena->start && o.cell_mm)
    arena->start = FirstFreeCell(*arena, world, *o.cell_mm, o.robot.body_diameter_mm);
  if (!arena->start)
    return Error{"the arena names no start pose ('start X Y H')", o.arena_file};
  const Pose2d start = *arena->start;
  if (floorsim::Collides(world, {start.x, start.y}, 0.5 * o.robot.body_diameter_mm)) {
    return Error{
        fmt::format("the start ({:.1f}, {:.1f}) mm leaves no room for a body {} mm "
                    "across",
                    start.x, start.y, o.robot.body_diameter_mm),
        o.arena_file};
  }
  Result<ArenaFloor> floor = BuildArenaFloor(*arena, o.robot.body_diameter_mm, {});
  if (!floor) return Error{floor.error().message, o.arena_file};

  const auto t0 = std::chrono::steady_clock::now();
  floorsim::FloorRobot robot(world, start, MakeSensorModel(o.sensor), o.robot);
  auto floor_motion = std::make_unique<FloorMotion>(o.motion);
  const FloorMotion& motion = *floor_motion;
  TopologicalCoverage controller(o.controller, std::move(floor_motion));
  const double dx =
      o.controller.strip_step > 0 ? o.controller.strip_step : o.robot.body_diameter_mm;
  FloorSimObserver observer(controller, robot, dx);
  RunLoopOptions loop;
  loop.max_steps = o.max_steps;
  const RunLoopResult end = RunPlanner(controller, robot, loop, observer);

  FloorSimResult r;
  r.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.reason = RunEndReason(end, o.max_steps);
  r.finished = end.end == RunEnd::kFinished;
  r.steps = end.calls;
  r.contacts = robot.contacts();
  r.senses = robot.senses();
  r.motion = motion.summary();
  r.controller = controller.summary();
  r.truth = robot.trace().poses;

  PathRunInputs in;
  in.path_source = "the body's true path";
  in.path_kind = "truth";
  // The wheels run at the cruising speed: along a move the centre does, in a turn in
  // place each wheel runs its arc, half the body across from the centre.
  double travelled = 0;
  for (std::size_t k = 0; k < r.truth.size(); ++k) {
    if (k > 0) {
      const Pose2d &a = r.truth[k - 1], &b = r.truth[k];
      travelled += std::hypot(b.x - a.x, b.y - a.y) +
                   0.5 * o.robot.body_diameter_mm *
                       std::abs(std::remainder(b.theta - a.theta, 2 * std::numbers::pi));
    }
    in.path_mm.push_back(Point2d{r.truth[k].x, r.truth[k].y});
    in.times_s.push_back(travelled / o.speed_mm_s);
  }
  r.times_s = in.times_s;
  PathRunOptions po;
  po.footprint.diameter_mm = o.robot.body_diameter_mm;
  po.dx_mm = dx;
  // The metrics' raster: 2 mm a pixel, coarser on floors so large that it would pass
  // 20 million pixels (a floor plan at a Khepera's scale).
  const double area_mm2 =
      (arena->max_mm.x - arena->min_mm.x) * (arena->max_mm.y - arena->min_mm.y);
  po.mm_per_px = std::max(po.mm_per_px, std::ceil(2 * std::sqrt(area_mm2 / 20e6)) / 2);
  Result<PathRunEvaluation> e = EvaluatePathRun(*floor, o.arena_file, in, po);
  if (!e) return e.error();
  r.json = e->ToJson();
  r.heat_map = e->heat_map;
  r.json["metrics_source"] = "truth";
  r.json["sensor"] = o.sensor.type;
  r.json["arena"] = o.arena_file;
  r.json["finished"] = r.finished;
  r.json["reason"] = r.reason;
  r.json["steps"] = r.steps;
  r.json["contacts"] = r.contacts;
  r.json["close_in_contacts"] = robot.close_in_contacts();
  r.json["follow_contacts"] = robot.follow_contacts();
  r.json["senses"] = r.senses;
  r.json["approaches"] = r.motion.approaches;
  r.json["wall_follows"] = r.motion.wall_follows;
  r.json["band_passes"] = r.motion.band_passes;
  r.json["bypasses"] = r.motion.bypasses;
  r.json["contour_moves"] = r.motion.contour_moves;
  r.json["contour_contacts"] = r.motion.contour_contacts;
  r.json["off_line_contacts"] = r.motion.off_line_contacts;
  r.json["joins"] = r.motion.joins;
  r.json["join_contacts"] = r.motion.join_contacts;
  r.json["path_by_part_mm"] = PathPartsJson(r.controller.path);
  r.json["run_seconds"] = r.seconds;

  if (controller.belief()) {
    r.record = BeliefRunRecord(controller, observer.trace(), o.arena_file);
    r.record.summary = r.json;
  }
  return r;
}

Status WriteFloorSimFolder(const std::string& dir, const FloorSimResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create the folder: " + ec.message(), dir};
  const std::filesystem::path d(dir);
  if (Status s = WriteTextFile((d / "metrics.json").string(), JsonText(r.json, 2) + "\n");
      !s)
    return s;
  std::string csv = "t_s,x_mm,y_mm,theta_rad\n";
  // A pose within a microsecond of the last one written is the same pose again (no
  // move, no turn, or less than 0.0001 mm of one): left out, so that the file is a
  // path `topocover metrics --truth` reads.
  double written = -1.0;
  for (std::size_t k = 0; k < r.truth.size(); ++k) {
    if (!(r.times_s[k] >= written + 1e-6)) continue;
    written = r.times_s[k];
    csv += fmt::format("{:.6f},{:.3f},{:.3f},{:.6f}\n", r.times_s[k], r.truth[k].x,
                       r.truth[k].y, r.truth[k].theta);
  }
  if (Status s = WriteTextFile((d / "truth.csv").string(), csv); !s) return s;
  std::vector<report::ImageFigure> figures;
  if (!r.heat_map.empty()) {
    if (Status s = WriteImageFile((d / "heat_map.png").string(), r.heat_map); !s)
      return s;
    std::vector<std::uint8_t> png;
    cv::imencode(".png", r.heat_map, png);
    figures.push_back(
        {"heat-map",
         report::DataUri("image/png", png),
         "the floor covered, from the body's true path",
         "The arena's floor (north up) as the body swept it: passes 1 to 8 and "
         "more on viridis, the coverable floor never covered red, floor the "
         "body cannot reach light grey",
         {},
         "heat_map.png"});
  }
  if (!r.record.trace.empty()) return WriteRunFolder(dir, r.record, figures);
  return OkStatus();
}

}  // namespace topocover::cli
