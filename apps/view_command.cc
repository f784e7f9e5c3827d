// topocover view: the run viewer in a browser.
#include "topocover/core/text_file.h"

#include "cli.h"
#include "local_server.h"
#include "page_args.h"
#include "report_html.h"
#include "run_json.h"
#include <fmt/core.h>

#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

int RunView(const PageArgs& a) {
  if (!a.IsValid()) return Fail("view", kExitBadInput, "give --out FILE or --serve");
  Result<RunRecord> run = ReadRunRecord(a.input);
  if (!run) return Fail("view", kExitBadInput, run.error().ToString());
  Result<std::string> page = BuildRunReport(*run);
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

  return [view]() { return RunView(*view); };
}

}  // namespace topocover::cli
