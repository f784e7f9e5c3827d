// The browser views of a run and of an environment: self-contained HTML pages
// (no network, no build step at view time) with the data embedded
// (docs/viewer.md).
#pragma once

#include "topocover/core/error.h"

#include "topocover/report/html.h"

#include "run_record.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace topocover::cli {

// The page's templates (apps/web/*.html, embedded at build time).
extern const std::string_view kViewerHtml;
extern const std::string_view kEditorHtml;

// The run viewer for a run (docs/run-json.md): world view, map view, inspector,
// statistics and replay, the run's metrics and, for a Khepera trial, its link's health
// and its contacts and bypasses; `figures` (inlined images) below them. An error for a
// trace of more than 255 distinct states or behaviours.
Result<std::string> BuildRunReport(const RunRecord& run,
                                   const std::vector<report::ImageFigure>& figures = {});

// The environment editor, opened on `env_text` (may be empty: a new 50 x 50 grid)
// named `name`. `can_run`: the page is served and may ask the server to run it.
std::string BuildEditorPage(std::string_view env_text, std::string_view name,
                            bool can_run);

}  // namespace topocover::cli
