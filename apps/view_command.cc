// topocover view: the run viewer in a browser; topocover edit: the environment
// editor; topocover env: check an environment file as the simulator reads it.
#include "topocover/controller/topological_coverage.h"
#include "topocover/environment/environment_format.h"
#include "topocover/environment/random_environment.h"
#include "topocover/gridworld/simulation.h"

#include "cli.h"
#include "local_server.h"
#include "report_html.h"
#include "run_json.h"
#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace topocover::cli {
namespace {

int Fail(const char* command, int code, const std::string& message) {
  std::cerr << "topocover " << command << ": " << message << "\n";
  return code;
}

Result<std::string> ReadText(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{std::string("cannot open ") + what, path};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{std::string("cannot read ") + what, path};
  return text.str();
}

Status WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{"cannot write", path};
  out << text;
  out.close();
  if (!out) return Error{"write failed", path};
  return OkStatus();
}

// A page written to a file, served, or both.
struct PageArgs {
  std::string input;  // run.json for view, an environment file for edit
  std::string out;
  bool serve = false;
  int port = 8080;
  bool IsValid() const { return !out.empty() || serve; }
};

int RunView(const PageArgs& a) {
  if (!a.IsValid()) return Fail("view", kExitBadInput, "give --out FILE or --serve");
  Result<RunRecord> run = ReadRunRecord(a.input);
  if (!run) return Fail("view", kExitBadInput, run.error().ToString());
  Result<std::string> page = BuildRunReport(*run);
  if (!page) return Fail("view", kExitBadInput, page.error().ToString());
  if (!a.out.empty()) {
    if (Status s = WriteText(a.out, *page); !s) {
      return Fail("view", kExitFailure, s.error().ToString());
    }
    fmt::print("wrote {} ({:.1f} MB)\n", a.out, page->size() / 1e6);
  }
  if (!a.serve) return kExitOk;
  const std::string html = std::move(*page);
  Status s = ServeLocal(a.port,
                        [&](const std::string& method, const std::string& path,
                            const std::string&) -> HttpReply {
                          if (IsPageRequest(method, path))
                            return {200, "text/html; charset=utf-8", html};
                          return NotFound();
                        });
  return s ? kExitOk : Fail("view", kExitBadInput, "--serve: " + s.error().ToString());
}

// Runs the topological controller on an environment text: the run.json document,
// or the parser's or the world's error.
Result<RunRecord> SimulateText(const std::string& text, const std::string& name) {
  Result<Environment> env = ParseEnvironment(text, name);
  if (!env) return env.error();
  Result<WorldMap> map = Rasterize(*env);
  if (!map) return map.error();
  Result<GridWorld> world = GridWorld::Create(std::move(*map));
  if (!world) return world.error();
  SimRobot robot(*world);
  TopologicalCoverage controller;
  SimulationOptions o;
  o.record_trace = true;
  const SimulationResult result = RunSimulation(*world, controller, robot, o);
  return SimRunRecord(
      RunInfo{name, "topological", 1, SimRobotOptions{}.sensor_range_cells}, *world,
      result, &controller);
}

int RunEdit(const PageArgs& a) {
  if (!a.IsValid()) return Fail("edit", kExitBadInput, "give --out FILE or --serve");
  std::string text;
  if (!a.input.empty()) {
    Result<std::string> t = ReadText(a.input, "environment file");
    if (!t) return Fail("edit", kExitBadInput, t.error().ToString());
    text = std::move(*t);
  }
  const std::string name =
      a.input.empty() ? "new.env" : std::filesystem::path(a.input).filename().string();
  if (!a.out.empty()) {
    if (Status s = WriteText(a.out, BuildEditorPage(text, name, false)); !s) {
      return Fail("edit", kExitFailure, s.error().ToString());
    }
    fmt::print("wrote {}\n", a.out);
  }
  if (!a.serve) return kExitOk;
  const std::string page = BuildEditorPage(text, name, true);
  Status s = ServeLocal(
      a.port,
      [&](const std::string& method, const std::string& path,
          const std::string& body) -> HttpReply {
        if (IsPageRequest(method, path)) return {200, "text/html; charset=utf-8", page};
        if (method == "POST" && path == "/run") {
          Result<RunRecord> run = SimulateText(body, name);
          if (!run) return {400, "text/plain; charset=utf-8", run.error().ToString()};
          Result<std::string> report = BuildRunReport(*run);
          if (!report)
            return {400, "text/plain; charset=utf-8", report.error().ToString()};
          return {200, "text/html; charset=utf-8", std::move(*report)};
        }
        return NotFound();
      });
  return s ? kExitOk : Fail("edit", kExitBadInput, "--serve: " + s.error().ToString());
}

struct EnvArgs {
  std::string file;
  std::optional<std::uint64_t> random_seed;
  int side = 50;
  double cell_size_m = 0.055;
  bool json = false;
};

int RunEnv(const EnvArgs& a) {
  if (a.random_seed) {
    if (a.side < 3 || a.side > kMaxGridSideCells) {
      return Fail("env", kExitBadInput,
                  "--side: must be 3 to " + std::to_string(kMaxGridSideCells) + " cells");
    }
    std::cout << WriteEnvironment(
        RandomEnvironment(*a.random_seed, RandomEnvironmentOptions::Scaled(a.side)));
    return kExitOk;
  }
  if (a.file.empty()) return Fail("env", kExitBadInput, "give a FILE or --random SEED");
  Result<Environment> env = LoadEnvironmentFile(a.file);
  if (!env) return Fail("env", kExitBadInput, env.error().ToString());
  RasterOptions r;
  r.cell_size_mm = a.cell_size_m * 1000.0;
  Result<WorldMap> map = Rasterize(*env, r);
  if (!map) return Fail("env", kExitBadInput, map.error().ToString());
  Result<GridWorld> world = GridWorld::Create(std::move(*map));
  if (!world) return Fail("env", kExitBadInput, world.error().ToString());
  long long obstacles = 0, standable = 0;
  for (int j = 0; j < world->height(); ++j) {
    for (int i = 0; i < world->width(); ++i) {
      obstacles += world->IsObstacle({i, j});
      standable += world->IsStandable({i, j});
    }
  }
  const long long reachable = [&] {
    const Grid<std::uint8_t> m = world->ReachableFrom(world->start().cell);
    long long n = 0;
    for (std::uint8_t v : m.data()) n += v != 0;
    return n;
  }();
  if (!a.json) {
    std::cout << WriteEnvironment(*env);
    fmt::print("# {} x {} cells: {} obstacle, {} the robot may stand on, {} reachable\n",
               world->width(), world->height(), obstacles, standable, reachable);
    return kExitOk;
  }
  nlohmann::json shapes = nlohmann::json::array();
  for (const Shape& s : env->shapes) {
    if (const auto* l = std::get_if<LineShape>(&s)) {
      shapes.push_back(
          {{"type", "line"}, {"x0", l->x0}, {"y0", l->y0}, {"x1", l->x1}, {"y1", l->y1}});
    } else {
      const auto& c = std::get<CircleShape>(s);
      shapes.push_back({{"type", "circle"}, {"cx", c.cx}, {"cy", c.cy}, {"r", c.r}});
    }
  }
  nlohmann::json j = {{"file", a.file},
                      {"units", env->unit == LengthUnit::kMillimetres ? "mm" : "cells"},
                      {"width", env->width},
                      {"height", env->height},
                      {"shapes", shapes},
                      {"grid", {{"width", world->width()}, {"height", world->height()}}},
                      {"obstacle_cells", obstacles},
                      {"standable_cells", standable},
                      {"reachable_cells", reachable},
                      {"start",
                       {{"x", world->start().cell.i},
                        {"y", world->start().cell.j},
                        {"heading", std::string(ToString(world->start().heading))}}},
                      {"canonical", WriteEnvironment(*env)}};
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

Runner AddViewCommands(CLI::App& app) {
  auto view = std::make_shared<PageArgs>();
  CLI::App* v = app.add_subcommand(
      "view",
      "Open a run (run.json) in the browser viewer: world and map views, node "
      "inspector, statistics and replay");
  v->add_option("run", view->input, "run.json written by `topocover sim --out DIR`")
      ->required();
  v->add_option("--out", view->out, "Write the viewer as one self-contained HTML file");
  v->add_flag("--serve", view->serve, "Serve the viewer on 127.0.0.1 until Ctrl-C");
  v->add_option("--port", view->port, "Port for --serve (0: any free port)")
      ->capture_default_str();

  auto edit = std::make_shared<PageArgs>();
  CLI::App* e = app.add_subcommand(
      "edit",
      "The environment editor in a browser: draw lines and circles, set the "
      "start, import and export the text format");
  e->add_option("file", edit->input,
                "Environment file to open (default: a new 50 x 50 grid)");
  e->add_option("--out", edit->out, "Write the editor as one self-contained HTML file");
  e->add_flag("--serve", edit->serve,
              "Serve the editor on 127.0.0.1 until Ctrl-C (with a Run button)");
  e->add_option("--port", edit->port, "Port for --serve (0: any free port)")
      ->capture_default_str();

  auto env = std::make_shared<EnvArgs>();
  CLI::App* n = app.add_subcommand(
      "env",
      "Check an environment file as the simulator reads it: its canonical text, "
      "shapes and cell counts");
  auto* file = n->add_option("file", env->file, "Environment file");
  auto* random = n->add_option("--random", env->random_seed,
                               "Print a seeded random environment of lines and circles "
                               "instead (the generator of docs/results.md)");
  random->excludes(file);
  n->add_option("--side", env->side,
                "Grid side for --random, cells (obstacles scale with the area)")
      ->capture_default_str();
  n->add_option("--cell-size", env->cell_size_m, "Metres per cell for `units mm` files")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  n->add_flag("--json", env->json, "Print JSON (shapes, counts, canonical text)");

  return [=, &app]() -> int {
    if (app.got_subcommand("view")) return RunView(*view);
    if (app.got_subcommand("edit")) return RunEdit(*edit);
    return RunEnv(*env);
  };
}

}  // namespace topocover::cli
