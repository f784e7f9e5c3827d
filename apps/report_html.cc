#include "report_html.h"

#include "topocover/report/html.h"
#include "topocover/report/line_chart.h"

#include <fmt/core.h>

#include <cstdint>
#include <map>
#include <vector>

namespace topocover::cli {
namespace {

template <class T>
void AppendLittleEndian(std::vector<std::uint8_t>* out, T v) {
  for (std::size_t b = 0; b < sizeof(T); ++b)
    out->push_back(static_cast<std::uint8_t>(v >> (8 * b)));
}

std::string Fill(std::string_view page, const std::string& data) {
  static constexpr std::string_view kMark = "/*TOPOCOVER_DATA*/";
  const std::size_t at = page.find(kMark);
  std::string out(page.substr(0, at));
  out += report::ScriptSafe(data);
  out += page.substr(at + kMark.size());
  return out;
}

// The run's metrics over its course (docs/metrics.md) as a table whose every number
// names its run.json key, and C(t) as a chart: those of them the run has.
std::string RunMetricsHtml(const nlohmann::json& summary) {
  if (!summary.is_object()) return "";
  const bool floor = summary.contains("path_length_mm");
  const std::string unit = floor ? " mm" : " cells";
  struct Row {
    const char* label;
    std::string key;
    int digits;
    std::string suffix;
    double scale = 1;
  };
  std::vector<Row> rows = {
      {"C", "C", 2, "%", 100},
      {"L", "L", 3, ""},
      {"path ||Pa||", floor ? "path_length_mm" : "path_length", 0, unit},
      {"productive path", floor ? "productive_path_mm" : "productive_path", 0, unit},
      {"transit path", floor ? "transit_path_mm" : "transit_path", 0, unit},
      {"covered more than once", "overlap_ratio", 1, "% of the covered", 100},
      {"turns", "turns", 0, ""},
      {"total rotation", "rotation_rad", 1, " rad"},
      {"strips", "strips", 0, ""},
      {"travels", "controller.travels", 0, ""}};
  const std::string t_unit = floor ? " s" : " steps";
  for (const char* p : {"50", "90", "95", "99"})
    rows.push_back({"time to C", std::string("time_to_coverage.") + p, 0, t_unit});
  std::string table;
  for (const Row& r : rows) {
    const nlohmann::json* v = &summary;
    for (std::size_t from = 0; v && from <= r.key.size();) {
      const std::size_t dot = std::min(r.key.find('.', from), r.key.size());
      const std::string part = r.key.substr(from, dot - from);
      v = v->is_object() && v->contains(part) ? &(*v)[part] : nullptr;
      from = dot + 1;
    }
    if (!v) continue;
    std::string label = r.label;
    if (r.key.rfind("time_to_coverage.", 0) == 0)
      label += " " + r.key.substr(r.key.find('.') + 1) + "%";
    const std::string cell =
        v->is_number()
            ? report::NumberHtml(r.key, v->get<double>(),
                                 fmt::format("{:.{}f}{}", r.scale * v->get<double>(),
                                             r.digits, r.suffix))
            : report::NumberHtml(r.key, std::nullopt, "never");
    table += report::TableRow(label, cell);
  }
  if (table.empty()) return "";
  std::string html =
      "<div><h2>Run metrics</h2><table id=\"metrics\">\n" + table + "</table></div>\n";
  const auto curve = summary.find("coverage_curve");
  if (curve != summary.end() && curve->is_array() && !curve->empty()) {
    report::LineChart chart;
    chart.id = "coverage-over-time";
    chart.title = floor ? "Coverage over time: C(t), t in seconds"
                        : "Coverage over time: C(t), t in motion commands";
    chart.x_label = floor ? "time (s)" : "motion commands";
    chart.y_label = "C (%)";
    chart.y_min = 0;
    chart.y_max = 100;
    report::ChartSeries s;
    s.label = "C(t)";
    for (const nlohmann::json& p : *curve) {
      if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
        s.points.push_back({p[0].get<double>(), 100 * p[1].get<double>()});
    }
    chart.series.push_back(std::move(s));
    if (chart.IsValid(nullptr))
      html +=
          "<div>" + report::ChartHtml(chart) + "</div>\n" + report::ChartLibraryHtml();
  }
  return html;
}

}  // namespace

Result<std::string> BuildRunReport(const RunRecord& run) {
  std::vector<std::uint8_t> xs, ys, hs, ss, bs, steps;
  std::map<std::string, int> state_index, behaviour_index;
  std::vector<std::string> states, behaviours;
  auto index = [](std::map<std::string, int>& idx, std::vector<std::string>& names,
                  const std::string& name) {
    auto [it, added] = idx.emplace(name, static_cast<int>(names.size()));
    if (added) names.push_back(name);
    return static_cast<std::uint8_t>(it->second);
  };
  for (const RunTraceStep& t : run.trace) {
    AppendLittleEndian(&xs, static_cast<std::uint16_t>(t.x));
    AppendLittleEndian(&ys, static_cast<std::uint16_t>(t.y));
    AppendLittleEndian(&steps, static_cast<std::uint32_t>(t.step));
    const std::size_t hk =
        std::string_view("NESW").find(t.heading.empty() ? '?' : t.heading[0]);
    hs.push_back(static_cast<std::uint8_t>(hk == std::string_view::npos ? 0 : hk));
    ss.push_back(index(state_index, states, t.state));
    bs.push_back(index(behaviour_index, behaviours, t.behaviour));
    if (states.size() > 255 || behaviours.size() > 255) {
      return Error{"run.json: more than 255 distinct states or behaviours", run.env};
    }
  }

  nlohmann::json data;
  data["meta"] = {{"env", run.env},
                  {"planner", run.planner},
                  {"sensor_range", run.sensor_range},
                  {"width", run.world.width},
                  {"height", run.world.height}};
  data["cells"] = run.world.cells;
  data["trace"] = {{"n", run.trace.size()},        {"x", report::Base64(xs)},
                   {"y", report::Base64(ys)},      {"h", report::Base64(hs)},
                   {"s", report::Base64(ss)},      {"b", report::Base64(bs)},
                   {"step", report::Base64(steps)}};
  data["names"] = {{"state", states}, {"behaviour", behaviours}};
  data["map"] = nullptr;
  if (run.map) {
    nlohmann::json nodes = nlohmann::json::array();
    for (const RunMapNode& node : run.map->nodes)
      nodes.push_back({node.tag, node.x, node.y});
    nlohmann::json events = nlohmann::json::array();
    for (const RunMapEvent& e : run.map_events)
      events.push_back({e.step, e.op, e.tag, e.other.value_or(0), e.kind});
    data["map"] = {{"nodes", std::move(nodes)}, {"events", std::move(events)}};
  }
  std::string page = Fill(kViewerHtml, data.dump());
  static constexpr std::string_view kMetricsMark = "<!--TOPOCOVER_METRICS-->";
  const std::size_t at = page.find(kMetricsMark);
  page.replace(at, kMetricsMark.size(), RunMetricsHtml(run.summary));
  return page;
}

std::string BuildEditorPage(std::string_view env_text, std::string_view name,
                            bool can_run) {
  const nlohmann::json data = {
      {"text", std::string(env_text)}, {"name", std::string(name)}, {"can_run", can_run}};
  return Fill(kEditorHtml, data.dump());
}

}  // namespace topocover::cli
