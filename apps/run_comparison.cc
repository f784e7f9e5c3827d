#include "run_comparison.h"

#include "topocover/core/text_file.h"
#include "topocover/report/html.h"
#include "topocover/report/json_path.h"
#include "topocover/report/line_chart.h"

#include "gnuplot_figure.h"
#include <boost/math/statistics/univariate_statistics.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

double NumberAt(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* v = report::JsonAt(doc, path);
  return v && v->is_number() ? v->get<double>() : NAN;
}

std::string GroupOf(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* v = report::JsonAt(doc, path);
  if (!v || v->is_null()) return "(none)";
  return v->is_string() ? v->get<std::string>() : v->dump();
}

double Median(std::vector<double> v) {
  return boost::math::statistics::median(v.begin(), v.end());
}

// The median and quartiles (the medians of the lower and upper halves) of sorted
// values (at least one).
struct Quartiles {
  double median, q1, q3;
};
Quartiles QuartilesOf(const std::vector<double>& sorted) {
  const std::size_t half = sorted.size() / 2;
  if (half == 0) return {sorted[0], sorted[0], sorted[0]};
  return {Median(sorted), Median({sorted.begin(), sorted.begin() + half}),
          Median({sorted.end() - half, sorted.end()})};
}

// A run's C at t: the curve holds C from each of its points to the next (its last C
// after its end, its first before its start).
double CoverageAt(const std::vector<std::pair<double, double>>& curve, double t) {
  const auto after = std::upper_bound(
      curve.begin(), curve.end(), t, [](double v, const auto& p) { return v < p.first; });
  return after == curve.begin() ? curve.front().second : std::prev(after)->second;
}

// A categorical palette (Tableau 10), one colour per group in turn.
const char* GroupColour(std::size_t g) {
  static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                   "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return kColours[g % 10];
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
                                                  "strips",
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
    if (const nlohmann::json* cc = report::JsonAt(r.doc, "coverage_curve");
        cc && cc->is_array()) {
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
      const Quartiles q = QuartilesOf(v);
      c.summaries.push_back({g, m, v.size(), q.median, q.q1, q.q3, v.front(), v.back()});
    }
    c.values.push_back(std::move(values));
  }
  return c;
}

std::vector<CoverageBand> GroupCoverageBands(const RunComparison& c,
                                             std::size_t samples) {
  samples = std::max<std::size_t>(samples, 2);
  std::vector<CoverageBand> bands;
  for (const std::string& g : c.groups) {
    std::vector<const std::vector<std::pair<double, double>>*> curves;
    double end = 0;
    for (std::size_t k = 0; k < c.curves.size(); ++k) {
      if (c.run_group[k] != g || c.curves[k].empty()) continue;
      curves.push_back(&c.curves[k]);
      end = std::max(end, c.curves[k].back().first);
    }
    if (curves.empty()) continue;
    CoverageBand b{g, curves.size(), {}, {}, {}, {}};
    for (std::size_t i = 0; i < samples; ++i) {
      const double t = end * static_cast<double>(i) / static_cast<double>(samples - 1);
      std::vector<double> at;
      for (const auto* curve : curves) at.push_back(CoverageAt(*curve, t));
      std::sort(at.begin(), at.end());
      const Quartiles q = QuartilesOf(at);
      b.t.push_back(t);
      b.median.push_back(q.median);
      b.q1.push_back(q.q1);
      b.q3.push_back(q.q3);
    }
    bands.push_back(std::move(b));
  }
  return bands;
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
  // C(t): every run's curve overlaid, or for many runs each group's median and
  // quartiles (GroupCoverageBands).
  const std::vector<CoverageBand> bands = GroupCoverageBands(c);
  const auto with_curves = static_cast<std::size_t>(std::count_if(
      c.curves.begin(), c.curves.end(), [](const auto& v) { return !v.empty(); }));
  Figure curves;
  curves.x_label = "t (motion commands on the grid, seconds on the floor)";
  curves.y_label = "coverage C";
  if (with_curves <= kMaxOverlaidCurves) {
    curves.title = fmt::format("Coverage over time, by {}", c.group_by);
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
  } else {
    curves.title = fmt::format(
        "Coverage over time by {}: median of the runs (solid), quartiles (dashed)",
        c.group_by);
    for (const CoverageBand& b : bands) {
      const int colour =
          static_cast<int>(std::find(c.groups.begin(), c.groups.end(), b.group) -
                           c.groups.begin()) +
          1;
      for (const auto* values : {&b.median, &b.q1, &b.q3}) {
        FigureSeries s{values == &b.median ? fmt::format("{} ({} runs)", b.group, b.runs)
                                           : std::string(),
                       FigureSeries::Style::kLine, b.t, *values, colour};
        s.dashed = values != &b.median;
        curves.series.push_back(std::move(s));
      }
    }
  }
  if (!curves.series.empty()) {
    curves.y_range = std::make_pair(0.0, 1.02);
    if (Status s = DrawFigure(curves, (folder / "coverage_curves").string()); !s)
      return s;
    figures.push_back("coverage_curves");
  }
  // One offline page: the table, every figure inlined, and C(t) by group as an
  // interactive chart.
  std::string html = report::PageStart("topocover: runs compared by " + c.group_by);
  html += fmt::format(
      "<h1>Runs compared by {0}</h1>\n<p>{1} runs; median, quartiles (Q1, Q3: the "
      "medians of the lower and upper halves) and range per group. Tables as "
      "<a href=\"comparison.csv\">CSV</a>, <a href=\"comparison.md\">Markdown</a>, "
      "<a href=\"comparison.tex\">LaTeX</a>.</p>\n<table id=\"summary\"><tr><th>metric"
      "</th><th>{0}</th><th>n</th><th>median</th><th>Q1</th><th>Q3</th><th>min</th>"
      "<th>max</th></tr>\n",
      report::Escape(c.group_by), c.sources.size());
  for (const GroupSummary& s : c.summaries) {
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}"
        "</td><td>{:.4g}</td><td>{:.4g}</td></tr>\n",
        report::Escape(s.metric), report::Escape(s.group), s.n, s.median, s.q1, s.q3,
        s.min, s.max);
  }
  html += "</table>\n";
  if (!bands.empty()) {
    report::LineChart chart;
    chart.id = "coverage-by-group";
    chart.title = fmt::format(
        "Coverage over time by {}: the median C(t) of each group's runs (solid) and its "
        "quartiles (dashed); t in motion commands on the grid, seconds on the floor",
        c.group_by);
    chart.x_label = "t";
    chart.y_label = "C (%)";
    chart.y_min = 0;
    chart.y_max = 100;
    for (std::size_t g = 0; g < bands.size(); ++g) {
      const CoverageBand& b = bands[g];
      const std::size_t colour =
          std::find(c.groups.begin(), c.groups.end(), b.group) - c.groups.begin();
      for (const auto& [name, values, dashed] : {std::tuple{"median", &b.median, false},
                                                 {"Q1", &b.q1, true},
                                                 {"Q3", &b.q3, true}}) {
        report::ChartSeries s;
        s.label = fmt::format("{} ({} runs): {}", b.group, b.runs, name);
        s.colour = GroupColour(colour);
        s.dashed = dashed;
        for (std::size_t i = 0; i < b.t.size(); ++i)
          s.points.push_back({b.t[i], 100 * (*values)[i]});
        chart.series.push_back(std::move(s));
      }
    }
    html += report::ChartHtml(chart);
  }
  html += "<div class=\"figures\">\n";
  for (const std::string& stem : figures) {
    Result<std::string> png =
        ReadTextFile((folder / (stem + ".png")).string(), "a figure");
    if (!png) return png.error();
    report::ImageFigure f;
    f.id = stem;
    f.src =
        report::DataUri("image/png", std::vector<std::uint8_t>(png->begin(), png->end()));
    f.alt = stem;
    f.caption = stem == "coverage_curves"
                    ? "Every run's C(t), coloured by group (gnuplot; also as PDF)"
                    : fmt::format("{} by {}: box plot of the runs (gnuplot; also as PDF)",
                                  stem.substr(4), c.group_by);
    f.link = stem + ".pdf";
    html += report::FigureHtml(f);
  }
  html += "</div>\n<h2>Runs</h2>\n<ul>\n";
  for (std::size_t k = 0; k < c.sources.size(); ++k) {
    html += fmt::format("<li>{}: {}</li>\n", report::Escape(c.run_group[k]),
                        report::Escape(c.sources[k]));
  }
  html += "</ul>\n";
  if (!bands.empty()) html += report::ChartLibraryHtml();
  html += report::PageEnd();
  return WriteTextFile((folder / "comparison.html").string(), html);
}

}  // namespace topocover::cli
