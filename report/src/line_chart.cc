#include "topocover/report/line_chart.h"

#include "topocover/report/html.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string_view>

namespace topocover::report {

// The embedded assets (report/CMakeLists.txt).
extern const std::string_view kUplotJs;
extern const std::string_view kUplotCss;
extern const std::string_view kUplotLicense;
extern const std::string_view kChartsJs;

bool LineChart::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (id.empty()) return fail("a chart needs an id");
  for (char c : id) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
      return fail("chart id '" + id +
                  "' has a character other than a letter, digit, - or _");
  }
  if (series.empty()) return fail("chart '" + id + "' has no series");
  for (const ChartSeries& s : series) {
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || (y && !std::isfinite(*y)))
        return fail("chart '" + id + "', series '" + s.label +
                    "': a number is not finite");
    }
  }
  if ((y_min && !std::isfinite(*y_min)) || (y_max && !std::isfinite(*y_max)))
    return fail("chart '" + id + "': its y range is not finite");
  return true;
}

std::string ChartHtml(const LineChart& chart) {
  if (std::string why; !chart.IsValid(&why)) {
    fmt::print(stderr, "ChartHtml: {}\n", why);
    std::abort();
  }
  nlohmann::json j;
  j["title"] = chart.title;
  j["x_label"] = chart.x_label;
  j["y_label"] = chart.y_label;
  j["y_min"] = chart.y_min ? nlohmann::json(*chart.y_min) : nlohmann::json(nullptr);
  j["y_max"] = chart.y_max ? nlohmann::json(*chart.y_max) : nlohmann::json(nullptr);
  nlohmann::json series = nlohmann::json::array();
  for (const ChartSeries& s : chart.series) {
    nlohmann::json xs = nlohmann::json::array(), ys = nlohmann::json::array();
    for (const auto& [x, y] : s.points) {
      xs.push_back(x);
      ys.push_back(y ? nlohmann::json(*y) : nlohmann::json(nullptr));
    }
    series.push_back({{"label", s.label},
                      {"colour", s.colour},
                      {"points_only", s.points_only},
                      {"dashed", s.dashed},
                      {"x", std::move(xs)},
                      {"y", std::move(ys)}});
  }
  j["series"] = std::move(series);
  return fmt::format(
      "<figure class=\"chart\" data-chart=\"{0}\"><div id=\"{0}\"></div>"
      "<figcaption>{1}</figcaption></figure>\n"
      "<script type=\"application/json\" class=\"tc-chart\" "
      "data-for=\"{0}\">{2}</script>\n",
      chart.id, Escape(chart.title), ScriptSafe(j.dump()));
}

std::string ChartLibraryHtml() {
  std::string html = "<style>";
  html += kUplotCss;
  html += "</style>\n<!-- uPlot, ";
  // The licence notice travels with the library's copy (MIT).
  std::string notice(kUplotLicense);
  for (std::size_t at = notice.find("--"); at != std::string::npos;
       at = notice.find("--"))
    notice.replace(at, 2, "- -");
  html += notice;
  html += " -->\n<script>";
  html += ScriptSafe(kUplotJs);
  html += "</script>\n<script>";
  html += ScriptSafe(kChartsJs);
  html += "</script>\n";
  return html;
}

}  // namespace topocover::report
