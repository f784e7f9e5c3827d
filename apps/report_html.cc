#include "report_html.h"

#include "topocover/report/html.h"
#include "topocover/report/json_path.h"
#include "topocover/report/line_chart.h"

#include <fmt/core.h>

#include <algorithm>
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

// A Khepera trial's course (run.json's `link_health` and `events`): the link's
// commands per second, retries and timeouts over time as charts, and where the
// contacts and bypasses happened as a table (the world view marks them).
std::string TrialCourseHtml(const nlohmann::json& summary) {
  std::string html;
  const auto health = summary.find("link_health");
  if (health != summary.end() && health->is_object() && health->contains("t_s")) {
    const nlohmann::json& h = *health;
    const std::size_t n = h["t_s"].size();
    report::LineChart rate, faults;
    rate.id = "link-rate";
    rate.title =
        "The link over time: commands per second (each second of the host's clock)";
    rate.x_label = "time (s)";
    rate.y_label = "commands per second";
    rate.y_min = 0;
    faults.id = "link-faults";
    faults.title = "The link over time: retries and timeouts so far";
    faults.x_label = "time (s)";
    faults.y_label = "count";
    faults.y_min = 0;
    report::ChartSeries commands{"commands per second", {}, "#1f77b4"};
    report::ChartSeries retries{"retries", {}, "#ff7f0e"},
        timeouts{"timeouts", {}, "#d62728"};
    for (std::size_t k = 0; k < n; ++k) {
      const double t = h["t_s"][k].get<double>();
      if (k > 0) {
        const double dt = t - h["t_s"][k - 1].get<double>();
        if (dt > 0) {
          commands.points.push_back(
              {t, (h["commands"][k].get<double>() - h["commands"][k - 1].get<double>()) /
                      dt});
        }
      }
      retries.points.push_back({t, h["retries"][k].get<double>()});
      timeouts.points.push_back({t, h["timeouts"][k].get<double>()});
    }
    double most = 1;  // an axis to 1 at least: no fault is a flat line at 0
    for (const auto& series : {&retries, &timeouts})
      for (const auto& [t, v] : series->points) most = std::max(most, v.value_or(0));
    faults.y_max = most;
    rate.series.push_back(std::move(commands));
    faults.series.push_back(std::move(retries));
    faults.series.push_back(std::move(timeouts));
    for (const report::LineChart* c : {&rate, &faults}) {
      if (c->IsValid(nullptr) && !c->series.front().points.empty())
        html += "<div>" + report::ChartHtml(*c) + "</div>\n";
    }
  }
  const auto events = summary.find("events");
  if (events != summary.end() && events->is_array()) {
    std::string rows;
    for (std::size_t k = 0; k < events->size(); ++k) {
      const nlohmann::json& e = (*events)[k];
      if (!e.is_object() || !e.contains("step") || !e.contains("kind")) continue;
      rows += fmt::format(
          "<tr><td class=\"n\">{}</td><td>{}</td><td class=\"n\">({}, {})</td></tr>\n",
          e["step"].dump(),
          report::Escape(e["kind"].is_string() ? e["kind"].get<std::string>()
                                               : e["kind"].dump()),
          e.value("x", 0), e.value("y", 0));
    }
    html += "<div><h2>Contacts and bypasses</h2>";
    html +=
        rows.empty()
            ? std::string("<p id=\"events-none\">none</p>")
            : "<table id=\"events\"><tr><th>step</th><th>what</th><th>cell</th></tr>\n" +
                  rows + "</table>";
    html +=
        "<p class=\"legend\"><span style=\"background:#ff8c00\"></span>contact "
        "<span style=\"background:#1565c0\"></span>bypass (marked on the world "
        "view)</p></div>\n";
  }
  return html;
}

// The run's metrics over its course (docs/metrics.md) as a table whose every number
// names its run.json key, and C(t) as a chart: those of them the run has.
// The table's rows of the metrics in `m`, each number's key prefixed by `prefix`.
std::string MetricsRows(const nlohmann::json& m, const std::string& prefix) {
  const nlohmann::json& summary = m;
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
    const nlohmann::json* v = report::JsonAt(summary, r.key);
    if (!v) continue;
    std::string label = r.label;
    if (r.key.rfind("time_to_coverage.", 0) == 0)
      label += " " + r.key.substr(r.key.find('.') + 1) + "%";
    const std::string cell =
        v->is_number()
            ? report::NumberHtml(prefix + r.key, v->get<double>(),
                                 fmt::format("{:.{}f}{}", r.scale * v->get<double>(),
                                             r.digits, r.suffix))
            : report::NumberHtml(prefix + r.key, std::nullopt, "never");
    table += report::TableRow(label, cell);
  }
  return table;
}

std::string RunMetricsHtml(const nlohmann::json& summary) {
  if (!summary.is_object()) return "";
  const bool floor = summary.contains("path_length_mm");
  const std::string table = MetricsRows(summary, "");
  std::string html;
  if (!table.empty()) {
    html = fmt::format(
        "<div><h2>Run metrics{}</h2><table id=\"metrics\">\n{}</table></div>\n",
        summary.value("metrics_source", "") == "odometry" ? " (odometry)" : "", table);
  }
  // An emulated trial's truth beside it (topocover view --truth).
  if (const auto truth = summary.find("truth");
      truth != summary.end() && truth->is_object()) {
    html +=
        "<div><h2>Run metrics (the emulator's truth)</h2><table id=\"truth-metrics\">\n" +
        MetricsRows(*truth, "truth.") + "</table></div>\n";
  }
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
    if (chart.IsValid(nullptr)) html += "<div>" + report::ChartHtml(chart) + "</div>\n";
  }
  html += TrialCourseHtml(summary);
  if (html.find("tc-chart") != std::string::npos) html += report::ChartLibraryHtml();
  return html;
}

}  // namespace

Result<std::string> BuildRunReport(const RunRecord& run,
                                   const std::vector<report::ImageFigure>& figures) {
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
  // A Khepera trial's contacts and bypasses: [step, kind, x, y], marked on the world.
  data["events"] = nlohmann::json::array();
  if (const auto e = run.summary.find("events");
      e != run.summary.end() && e->is_array()) {
    for (const nlohmann::json& ev : *e) {
      if (ev.is_object() && ev.contains("step") && ev.contains("kind"))
        data["events"].push_back(
            {ev["step"], ev["kind"], ev.value("x", 0), ev.value("y", 0)});
    }
  }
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
  // Bytes that are not UTF-8 (a file name, a comment in another encoding) are shown
  // as U+FFFD rather than refused.
  std::string page = Fill(
      kViewerHtml, data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  static constexpr std::string_view kMetricsMark = "<!--TOPOCOVER_METRICS-->";
  const std::size_t at = page.find(kMetricsMark);
  std::string extra = RunMetricsHtml(run.summary);
  for (const report::ImageFigure& f : figures)
    extra += "<div>" + report::FigureHtml(f) + "</div>\n";
  page.replace(at, kMetricsMark.size(), extra);
  return page;
}

std::string BuildEditorPage(std::string_view env_text, std::string_view name,
                            bool can_run) {
  const nlohmann::json data = {
      {"text", std::string(env_text)}, {"name", std::string(name)}, {"can_run", can_run}};
  return Fill(kEditorHtml,
              data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace topocover::cli
