// topocover view: the run viewer in a browser.
#include "topocover/core/text_file.h"
#include "topocover/evaluation/evaluate_path.h"

#include "arena_flags.h"
#include "cli.h"
#include "local_server.h"
#include "page_args.h"
#include "report_html.h"
#include "run_json.h"
#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct ViewArgs {
  PageArgs page;
  std::string truth;  // an emulated trial's truth (topocover emulate --truth)
  ArenaFlags arena;   // the arena it ran in
  double robot_diameter_mm = 55.0;
};

std::vector<std::uint8_t> Png(const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  cv::imencode(".png", image, bytes);
  return bytes;
}

int RunView(const ViewArgs& v) {
  const PageArgs& a = v.page;
  if (!a.IsValid()) return Fail("view", kExitBadInput, "give --out FILE or --serve");
  if (!v.truth.empty() && v.arena.file.empty())
    return Fail("view", kExitBadInput,
                "--truth needs --arena, the arena the trial ran in");
  Result<RunRecord> run = ReadRunRecord(a.input);
  if (!run) return Fail("view", kExitBadInput, run.error().ToString());
  std::vector<report::ImageFigure> figures;
  // The floor as the trial's odometry covered it, where `khepera --arena` drew it.
  const std::filesystem::path odometry_heat =
      std::filesystem::path(a.input).parent_path() / "heat_map.png";
  if (run->summary.value("metrics_source", "") == "odometry" &&
      std::filesystem::exists(odometry_heat)) {
    const cv::Mat image = cv::imread(odometry_heat.string(), cv::IMREAD_COLOR);
    if (image.empty())
      return Fail("view", kExitBadInput,
                  odometry_heat.string() + ": cannot read the image");
    figures.push_back({"heat-map",
                       report::DataUri("image/png", Png(image)),
                       "the floor covered, from the odometry",
                       "The arena's floor as the robot's odometry says it was covered "
                       "(passes on viridis, the coverable floor never covered red)",
                       {},
                       odometry_heat.filename().string()});
  }
  if (!v.truth.empty()) {
    Result<ArenaFloor> arena = ArenaFloorFrom(v.arena, v.robot_diameter_mm);
    if (!arena)
      return Fail("view", kExitBadInput, "--arena: " + arena.error().ToString());
    Result<PathRunInputs> truth = TruthRunInputs(v.truth);
    if (!truth)
      return Fail("view", kExitBadInput, "--truth: " + truth.error().ToString());
    const PathRunInputs& in = *truth;
    PathRunOptions o;
    o.footprint.diameter_mm = v.robot_diameter_mm;
    o.dx_mm = v.robot_diameter_mm;
    Result<PathRunEvaluation> e = EvaluatePathRun(*arena, v.arena.file, in, o);
    if (!e) return Fail("view", kExitBadInput, "--truth: " + e.error().ToString());
    run->summary["truth"] = e->ToJson();
    figures.push_back(
        {"truth-heat-map",
         report::DataUri("image/png", Png(e->heat_map)),
         "the floor covered, from the emulator's truth",
         "The arena's floor as the emulated robot truly covered it: passes "
         "1 to 8 and more on viridis, the coverable floor it left uncovered "
         "red, floor the body cannot reach light grey",
         {},
         ""});
  }
  Result<std::string> page = BuildRunReport(*run, figures);
  if (!page) return Fail("view", kExitBadInput, page.error().ToString());
  if (!a.out.empty()) {
    if (Status s = WriteTextFile(a.out, *page); !s) {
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

}  // namespace

Runner AddViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  PageArgs* view = &args->page;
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
  v->add_option("--truth", args->truth,
                "An emulated trial's truth (topocover emulate --truth): its metrics and "
                "the floor it covered beside the robot's belief");
  AddArenaFlags(v, &args->arena, /*required=*/false,
                "With --truth: the arena the trial ran in (units mm)");
  v->add_option(
       "--robot-diameter-mm", args->robot_diameter_mm,
       "With --truth: the robot's diameter (its footprint and the strips' spacing)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10000.0));

  return [args]() { return RunView(*args); };
}

}  // namespace topocover::cli
