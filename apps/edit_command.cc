// topocover edit: the environment editor in a browser.
#include "topocover/core/text_file.h"

#include "cli.h"
#include "local_server.h"
#include "page_args.h"
#include "report_html.h"
#include "sim_job.h"
#include <fmt/core.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

int RunEdit(const PageArgs& a) {
  if (!a.IsValid()) return Fail("edit", kExitBadInput, "give --out FILE or --serve");
  std::string text;
  if (!a.input.empty()) {
    Result<std::string> t = ReadTextFile(a.input, "the environment file");
    if (!t) return Fail("edit", kExitBadInput, t.error().ToString());
    text = std::move(*t);
  }
  const std::string name =
      a.input.empty() ? "new.env" : std::filesystem::path(a.input).filename().string();
  if (!a.out.empty()) {
    if (Status s = WriteTextFile(a.out, BuildEditorPage(text, name, false)); !s) {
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
          Result<RunRecord> run = SimulateEnvironmentText(body, name);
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

Runner AddEditCommand(CLI::App& app) {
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

  return [edit]() { return RunEdit(*edit); };
}

}  // namespace topocover::cli
