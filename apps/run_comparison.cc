#include "run_comparison.h"

#include "topocover/core/text_file.h"

#include "gnuplot_figure.h"
#include "report_html.h"
#include <boost/math/statistics/univariate_statistics.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

// The field at a dotted path ("time_to_coverage.90"), or nullptr.
const nlohmann::json* Field(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* at = &doc;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot - start);
    if (!at->is_object()) return nullptr;
    const auto it = at->find(key);
    if (it == at->end()) return nullptr;
    at = &*it;
    if (dot == std::string::npos) return at;
    start = dot + 1;
  }
}

double NumberAt(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* v = Field(doc, path);
  return v && v->is_number() ? v->get<double>() : NAN;
}

std::string GroupOf(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* v = Field(doc, path);
  if (!v || v->is_null()) return "(none)";
  return v->is_string() ? v->get<std::string>() : v->dump();
}

double Median(std::vector<double> v) {
  return boost::math::statistics::median(v.begin(), v.end());
}

std::string Html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Tex(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '%' || c == '&' || c == '#' || c == '$') out += '\\';
    out += c;
  }
  return out;
}

std::string SafeName(const std::string& metric) {
  std::string out;
  for (char c : metric) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

}  // namespace

const std::vector<std::string> kDefaultMetrics = {"C",
                                                  "L",
                                                  "L0",
                                                  "path_length",
                                                  "path_length_mm",
                                                  "productive_path",
                                                  "productive_path_mm",
                                                  "transit_path",
                                                  "transit_path_mm",
                                                  "overlap_ratio",
                                                  "turns",
                                                  "rotation_rad",
                                                  "time_to_coverage.50",
                                                  "time_to_coverage.90",
                                                  "time_to_coverage.99"};

bool ComparisonOptions::IsValid(std::string* error) const {
  if (group_by.empty()) {
    if (error) *error = "the field to group by must not be empty";
    return false;
  }
  for (const std::string& m : metrics) {
    if (m.empty()) {
      if (error) *error = "a metric's field must not be empty";
      return false;
    }
  }
  return true;
}

Result<std::vector<RunDocument>> LoadRunDocuments(const std::vector<std::string>& paths) {
  std::vector<RunDocument> runs;
  for (const std::string& p : paths) {
    std::string file = p;
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      file.clear();
      for (const char* name : {"run.json", "metrics.json"}) {
        if (fs::is_regular_file(fs::path(p) / name, ec)) {
          file = (fs::path(p) / name).string();
          break;
        }
      }
      if (file.empty()) return Error{"a folder without run.json or metrics.json", p};
    }
    Result<std::string> text = ReadTextFile(file, "the run's JSON");
    if (!text) return text.error();
    nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return Error{"not a JSON object", file};
    runs.push_back({file, std::move(doc)});
  }
  return runs;
}

RunComparison CompareRuns(const std::vector<RunDocument>& runs,
                          const ComparisonOptions& options) {
  RunComparison c;
  c.group_by = options.group_by;
  for (const RunDocument& r : runs) {
    c.sources.push_back(r.source);
    c.run_group.push_back(GroupOf(r.doc, options.group_by));
    if (std::find(c.groups.begin(), c.groups.end(), c.run_group.back()) == c.groups.end())
      c.groups.push_back(c.run_group.back());
    std::vector<std::pair<double, double>> curve;
    if (const nlohmann::json* cc = Field(r.doc, "coverage_curve"); cc && cc->is_array()) {
      for (const nlohmann::json& p : *cc) {
        if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
          curve.emplace_back(p[0].get<double>(), p[1].get<double>());
      }
    }
    c.curves.push_back(std::move(curve));
  }
  const std::vector<std::string>& wanted =
      options.metrics.empty() ? kDefaultMetrics : options.metrics;
  for (const std::string& m : wanted) {
    std::vector<double> values;
    for (const RunDocument& r : runs) values.push_back(NumberAt(r.doc, m));
    const bool any = std::any_of(values.begin(), values.end(),
                                 [](double v) { return !std::isnan(v); });
    if (!any && options.metrics.empty()) continue;  // a default none of the runs has
    c.metrics.push_back(m);
    for (const std::string& g : c.groups) {
      std::vector<double> v;
      for (std::size_t k = 0; k < values.size(); ++k) {
        if (c.run_group[k] == g && !std::isnan(values[k])) v.push_back(values[k]);
      }
      if (v.empty()) continue;
      std::sort(v.begin(), v.end());
      const std::size_t half = v.size() / 2;
      GroupSummary s{g, m, v.size(), Median(v), v.front(), v.back(), v.front(), v.back()};
      if (half > 0) {
        s.q1 = Median({v.begin(), v.begin() + half});
        s.q3 = Median({v.end() - half, v.end()});
      }
      c.summaries.push_back(s);
    }
    c.values.push_back(std::move(values));
  }
  return c;
}

std::string RunComparison::Csv() const {
  std::string out = "group,metric,n,median,q1,q3,min,max\n";
  for (const GroupSummary& s : summaries) {
    out += fmt::format("\"{}\",{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", s.group,
                       s.metric, s.n, s.median, s.q1, s.q3, s.min, s.max);
  }
  return out;
}

std::string RunComparison::Markdown() const {
  std::string out = fmt::format(
      "{} runs grouped by `{}`; median, interquartile range and range per group.\n\n"
      "| metric | {} | n | median | IQR (Q1 to Q3) | min | max |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n",
      sources.size(), group_by, group_by);
  for (const GroupSummary& s : summaries) {
    out += fmt::format("| {} | {} | {} | {:.4g} | {:.4g} to {:.4g} | {:.4g} | {:.4g} |\n",
                       s.metric, s.group, s.n, s.median, s.q1, s.q3, s.min, s.max);
  }
  return out;
}

std::string RunComparison::Latex() const {
  std::string out = fmt::format(
      "% {} runs grouped by {}; needs \\usepackage{{booktabs}}\n"
      "\\begin{{tabular}}{{llrrrrrr}}\n\\toprule\n"
      "metric & {} & $n$ & median & $Q_1$ & $Q_3$ & min & max \\\\\n\\midrule\n",
      sources.size(), Tex(group_by), Tex(group_by));
  for (const GroupSummary& s : summaries) {
    out +=
        fmt::format("{} & {} & {} & {:.4g} & {:.4g} & {:.4g} & {:.4g} & {:.4g} \\\\\n",
                    Tex(s.metric), Tex(s.group), s.n, s.median, s.q1, s.q3, s.min, s.max);
  }
  return out + "\\bottomrule\n\\end{tabular}\n";
}

Status WriteComparison(const RunComparison& c, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{"cannot create the folder: " + ec.message(), dir};
  const fs::path folder(dir);
  for (const auto& [name, text] :
       {std::pair{"comparison.csv", c.Csv()}, std::pair{"comparison.md", c.Markdown()},
        std::pair{"comparison.tex", c.Latex()}}) {
    if (Status s = WriteTextFile((folder / name).string(), text); !s) return s;
  }
  std::vector<std::string> figures;
  for (std::size_t m = 0; m < c.metrics.size(); ++m) {
    Figure f;
    f.title = fmt::format("{} by {}", c.metrics[m], c.group_by);
    f.x_label = c.group_by;
    f.y_label = c.metrics[m];
    f.legend = false;
    for (std::size_t g = 0; g < c.groups.size(); ++g) {
      FigureSeries box{
          c.groups[g], FigureSeries::Style::kBox, {}, {}, static_cast<int>(g) + 1};
      for (std::size_t k = 0; k < c.values[m].size(); ++k) {
        if (c.run_group[k] == c.groups[g] && !std::isnan(c.values[m][k])) {
          box.x.push_back(static_cast<double>(g + 1));
          box.y.push_back(c.values[m][k]);
        }
      }
      if (!box.y.empty()) f.series.push_back(std::move(box));
    }
    if (f.series.empty()) continue;
    const std::string stem = "box_" + SafeName(c.metrics[m]);
    if (Status s = DrawFigure(f, (folder / stem).string()); !s) return s;
    figures.push_back(stem);
  }
  Figure curves;
  curves.title = fmt::format("Coverage over time, by {}", c.group_by);
  curves.x_label = "t (motion commands on the grid, seconds on the floor)";
  curves.y_label = "coverage C";
  std::vector<bool> named(c.groups.size(), false);
  for (std::size_t k = 0; k < c.curves.size(); ++k) {
    if (c.curves[k].empty()) continue;
    const auto g = static_cast<std::size_t>(
        std::find(c.groups.begin(), c.groups.end(), c.run_group[k]) - c.groups.begin());
    FigureSeries s{named[g] ? "" : c.groups[g],
                   FigureSeries::Style::kLine,
                   {},
                   {},
                   static_cast<int>(g) + 1};
    named[g] = true;
    for (const auto& [t, cov] : c.curves[k]) {
      s.x.push_back(t);
      s.y.push_back(cov);
    }
    curves.series.push_back(std::move(s));
  }
  if (!curves.series.empty()) {
    curves.y_range = std::make_pair(0.0, 1.02);
    if (Status s = DrawFigure(curves, (folder / "coverage_curves").string()); !s)
      return s;
    figures.push_back("coverage_curves");
  }
  // One offline page: the table and every figure inlined.
  std::string html = fmt::format(
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<title>topocover: runs compared by {0}</title><style>body{{font-family:sans-serif;"
      "max-width:1100px;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:"
      "1px solid #ccc;padding:2px 8px;text-align:right}}td:first-child,td:nth-child(2)"
      "{{text-align:left}}img{{max-width:100%}}</style></head><body>\n"
      "<h1>Runs compared by {0}</h1>\n<p>{1} runs; median, quartiles (Q1, Q3: the "
      "medians of the lower and upper halves) and range per group. Tables as "
      "<a href=\"comparison.csv\">CSV</a>, <a href=\"comparison.md\">Markdown</a>, "
      "<a href=\"comparison.tex\">LaTeX</a>.</p>\n<table id=\"summary\"><tr><th>metric"
      "</th><th>{0}</th><th>n</th><th>median</th><th>Q1</th><th>Q3</th><th>min</th>"
      "<th>max</th></tr>\n",
      Html(c.group_by), c.sources.size());
  for (const GroupSummary& s : c.summaries) {
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}"
        "</td><td>{:.4g}</td><td>{:.4g}</td></tr>\n",
        Html(s.metric), Html(s.group), s.n, s.median, s.q1, s.q3, s.min, s.max);
  }
  html += "</table>\n";
  for (const std::string& stem : figures) {
    Result<std::string> png =
        ReadTextFile((folder / (stem + ".png")).string(), "a figure");
    if (!png) return png.error();
    html += fmt::format(
        "<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0} "
        "(<a href=\"{0}.pdf\">PDF</a>)</figcaption></figure>\n",
        stem, Base64(std::vector<std::uint8_t>(png->begin(), png->end())));
  }
  html += "<h2>Runs</h2>\n<ul>\n";
  for (std::size_t k = 0; k < c.sources.size(); ++k)
    html += fmt::format("<li>{}: {}</li>\n", Html(c.run_group[k]), Html(c.sources[k]));
  html += "</ul>\n</body></html>\n";
  return WriteTextFile((folder / "comparison.html").string(), html);
}

}  // namespace topocover::cli
