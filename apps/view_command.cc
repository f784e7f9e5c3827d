// topocover view: the run viewer in a browser; topocover edit: the environment
// editor in a browser.
#include "topocover/controller/topological_coverage.h"
#include "topocover/environment/environment_format.h"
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

  return [=, &app]() -> int {
    if (app.got_subcommand("view")) return RunView(*view);
    return RunEdit(*edit);
  };
}

}  // namespace topocover::cli
