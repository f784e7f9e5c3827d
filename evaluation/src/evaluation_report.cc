#include "evaluation_report.h"

#include "topocover/core/version.h"
#include "topocover/report/html.h"
#include "topocover/report/json_path.h"
#include "topocover/report/line_chart.h"

#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>

namespace topocover {
namespace {

namespace fs = std::filesystem;
using report::Escape;
using report::NumberHtml;
using report::TableRow;

// Colours of the floor pictures (BGR), and the same as CSS for their legends.
const cv::Vec3b kOutside{60, 60, 60};
const cv::Vec3b kUnreachable{215, 215, 215};
const cv::Vec3b kUncovered{60, 60, 230};
constexpr int kMaxPasses = 8;  // the heat map's scale ends at 8 passes and more

std::string Css(const cv::Vec3b& bgr) {
  return fmt::format("rgb({},{},{})", bgr[2], bgr[1], bgr[0]);
}

cv::Vec3b Viridis(int passes) {
  cv::Mat v(1, 1, CV_8U, cv::Scalar(255.0 * std::min(passes, kMaxPasses) / kMaxPasses));
  cv::Mat c;
  cv::applyColorMap(v, c, cv::COLORMAP_VIRIDIS);
  return c.at<cv::Vec3b>(0, 0);
}

// The number at `key` shown by `format` (of the value times `scale`), or `absent`
// where the JSON holds null.
std::string Num(const nlohmann::json& j, const std::string& key,
                const std::function<std::string(double)>& format,
                const std::string& absent = "n/a") {
  const nlohmann::json* v = report::JsonAt(j, key);
  if (!v || !v->is_number()) return NumberHtml(key, std::nullopt, absent);
  const double x = v->get<double>();
  return NumberHtml(key, x, format(x));
}

auto Percent(int digits) {
  return [digits](double x) { return fmt::format("{:.{}f}%", 100 * x, digits); };
}
auto Fixed(int digits, std::string unit = "") {
  return [digits, unit](double x) { return fmt::format("{:.{}f}{}", x, digits, unit); };
}

std::vector<std::uint8_t> Png(const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  if (!image.empty()) cv::imencode(".png", image, bytes);
  return bytes;
}

std::string Figure(const std::string& id, const cv::Mat& image, const std::string& file,
                   const std::string& caption, std::vector<report::LegendEntry> legend) {
  report::ImageFigure f;
  f.id = id;
  f.src = report::DataUri("image/png", Png(image));
  f.alt = caption;
  f.caption = caption;
  f.legend = std::move(legend);
  f.link = file;
  return report::FigureHtml(f);
}

std::string ResultsTable(const TrialEvaluation& e, const nlohmann::json& m) {
  std::string t = "<table class=\"results\">\n";
  t += TableRow("C, coverage (path composite)",
                Num(m, "C", Percent(2)) + " &nbsp; 95% interval " +
                    Num(m, "C_interval.0", Percent(2)) + " to " +
                    Num(m, "C_interval.1", Percent(2)));
  t += TableRow("L, normalised path length",
                Num(m, "L", Fixed(3)) + " &nbsp; 95% interval " +
                    Num(m, "L_interval.0", Fixed(3)) + " to " +
                    Num(m, "L_interval.1", Fixed(3)));
  t += TableRow("L0, without scaling by C", Num(m, "L0", Fixed(3)));
  t += TableRow("path ||Pa|| (the video's)", Num(m, "path_length_mm", Fixed(0, " mm")));
  if (e.log) {
    t += TableRow("encoder path (the trial's log)",
                  Num(m, "encoder_path_mm", Fixed(0, " mm")) + ", L " +
                      Num(m, "L_encoder", Fixed(3)));
  }
  t += TableRow("minimal path ||Pm||", Num(m, "minimal_path_mm", Fixed(0, " mm")));
  t += TableRow("floor covered / coverable",
                Num(m, "covered_mm2", [](double x) { return fmt::format("{:.0f}", x); }) +
                    " / " + Num(m, "coverable_mm2", [](double x) {
                      return fmt::format("{:.0f} mm&sup2;", x);
                    }));
  if (e.visible_only) {
    t += TableRow("coverable floor out of view, left out",
                  Num(m, "coverable_unseen_fraction", Percent(2)));
  }
  t +=
      TableRow("C (appearance composite)", Num(m, "composites.appearance.C", Percent(2)));
  t += TableRow("IoU of the two composites", Num(m, "composites.iou", Fixed(3)));
  t += TableRow("productive / transit path",
                Num(m, "productive_path_mm", Fixed(0)) + " / " +
                    Num(m, "transit_path_mm", Fixed(0, " mm")));
  t += TableRow("floor covered more than once",
                Num(m, "overlap_ratio", Percent(1)) + " of the floor covered");
  t += TableRow("turns, total rotation", Num(m, "turns", Fixed(0)) + ", " +
                                             Num(m, "rotation_rad", Fixed(1, " rad")));
  std::string times;
  for (int p : kCoverageMilestones) {
    if (!times.empty()) times += ", ";
    times += fmt::format("{}%: ", p) +
             Num(m, fmt::format("time_to_coverage.{}", p), Fixed(1, " s"), "never");
  }
  t += TableRow("time to C of the coverable floor", times);
  t += TableRow("frames tracked / lost / in all", Num(m, "tracked", Fixed(0)) + " / " +
                                                      Num(m, "lost", Fixed(0)) + " / " +
                                                      Num(m, "frames", Fixed(0)));
  return t + "</table>\n";
}

std::string InputsTable(const nlohmann::json& m) {
  std::string t = "<table class=\"inputs\">\n";
  const nlohmann::json& in = m.at("inputs");
  for (auto it = in.begin(); it != in.end(); ++it) {
    const std::string shown = it->is_string() ? it->get<std::string>() : it->dump();
    t += TableRow(it.key(), fmt::format("<span data-input=\"{}\">{}</span>",
                                        Escape(it.key()), Escape(shown)));
  }
  t += TableRow("suite", "topocover " + Escape(m.at("suite_version").get<std::string>()));
  return t + "</table>\n";
}

report::LineChart CoverageChart(const TrialEvaluation& e) {
  report::LineChart c;
  c.id = "coverage-over-time";
  c.title =
      "Coverage over time: C(t), the share of the coverable floor covered by time t";
  c.x_label = "time (s)";
  c.y_label = "C (%)";
  c.y_min = 0;
  c.y_max = 100;
  report::ChartSeries s;
  s.label = "C(t)";
  for (const auto& [t, cov] : DecimatedCurve(e.coverage.curve))
    s.points.push_back({t, 100 * cov});
  c.series.push_back(std::move(s));
  return c;
}

report::LineChart TrackingChart(const TrialEvaluation& e) {
  report::LineChart c;
  c.id = "tracking-confidence";
  c.title =
      "Tracking over time: the tracker's confidence in each frame (a break in the line "
      "where the robot was lost), and the lost frames";
  c.x_label = "time (s)";
  c.y_label = "confidence";
  c.y_min = 0;
  c.y_max = 1;
  report::ChartSeries conf, lost;
  conf.label = "confidence";
  lost.label = "lost frame";
  lost.colour = "#d62728";
  lost.points_only = true;
  for (const TrialEvaluation::FrameQuality& q : e.track_quality) {
    conf.points.push_back({q.t_s, q.lost ? std::nullopt : std::optional(q.confidence)});
    lost.points.push_back({q.t_s, q.lost ? std::optional(0.0) : std::nullopt});
  }
  c.series.push_back(std::move(conf));
  c.series.push_back(std::move(lost));
  return c;
}

}  // namespace

void DrawScaleBar(cv::Mat* image, double mm_per_px) {
  const double width_mm = image->cols * mm_per_px;
  double bar_mm = 1;
  for (double step : {1.0, 2.0, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 250.0, 500.0,
                      1000.0, 2000.0, 5000.0}) {
    if (step <= width_mm / 5) bar_mm = step;
  }
  const int bar_px = static_cast<int>(std::lround(bar_mm / mm_per_px));
  const std::string label = fmt::format("{:g} mm", bar_mm);
  const double scale = 0.4;
  int base = 0;
  const cv::Size text = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  const int x0 = 6, y0 = image->rows - 6;
  const int box_w = std::max(bar_px, text.width) + 8, box_h = text.height + base + 12;
  cv::rectangle(*image, cv::Rect(x0 - 4, y0 - box_h, box_w, box_h + 2),
                cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(*image, cv::Rect(x0, y0 - 5, bar_px, 4), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(*image, label, cv::Point(x0, y0 - 9), cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

cv::Mat HeatMapImage(const cv::Mat& passes, const ArenaRaster& raster) {
  // Passes 1 .. kMaxPasses (and more) onto viridis, then the classes of floor
  // without a pass painted over it.
  cv::Mat clamped;
  cv::min(passes, kMaxPasses, clamped);
  cv::Mat scaled;
  clamped.convertTo(scaled, CV_8U, 255.0 / kMaxPasses);
  cv::Mat out;
  cv::applyColorMap(scaled, out, cv::COLORMAP_VIRIDIS);
  out.setTo(cv::Scalar(kUncovered), passes == 0);
  out.setTo(cv::Scalar(kUnreachable), raster.coverable == 0);
  out.setTo(cv::Scalar(kOutside), raster.free == 0);
  DrawScaleBar(&out, raster.raster.mm_per_px);
  return out;
}

std::string EvaluationReportHtml(const TrialEvaluation& e, const nlohmann::json& m,
                                 const EvaluationImages& images) {
  std::string html = report::PageStart("topocover evaluation: " + e.video);
  html +=
      "<h1>Evaluation of " + Escape(fs::path(e.video).filename().string()) + "</h1>\n";
  html += "<h2>Results</h2>\n" + ResultsTable(e, m);
  if (e.damage) html += "<p class=\"warning\">" + Escape(*e.damage) + "</p>\n";

  html += "<h2>The trial</h2>\n<div class=\"figures\">\n";
  html += Figure("frame", images.frame_overlay, "",
                 "A frame of the video, with the arena's walls, the edge of the floor "
                 "the robot's body can cover, and the tracked path",
                 {{"rgb(255,220,0)", "walls' surfaces"},
                  {"rgb(0,200,255)", "edge of the coverable floor"},
                  {"rgb(0,200,0)", "tracked path"},
                  {"rgb(0,80,255)", "tracked centre, once a second"},
                  {"rgb(230,0,0)", "lost: from where last seen to where seen again"}});
  std::vector<report::LegendEntry> passes;
  for (int n : {1, 2, 3, 4, 6, kMaxPasses}) {
    passes.push_back({Css(Viridis(n)), n == kMaxPasses ? fmt::format("{}+ passes", n)
                                       : n == 1        ? std::string("1 pass")
                                                       : fmt::format("{} passes", n)});
  }
  passes.push_back({Css(kUncovered), "coverable, never covered"});
  passes.push_back({Css(kUnreachable), "free floor the body cannot reach"});
  passes.push_back({Css(kOutside), "walls, obstacles, outside"});
  html += Figure("heat-map", images.heat_map, "heat_map.png",
                 "The floor seen from above (north up): how often the robot's footprint "
                 "passed over each point, and the coverable floor it left uncovered",
                 std::move(passes));
  html += "</div>\n";
  html += report::ChartHtml(CoverageChart(e));
  html += report::ChartHtml(TrackingChart(e));

  html += "<h2>The two composites</h2>\n<div class=\"figures\">\n";
  const std::vector<report::LegendEntry> floor_legend = {
      {"rgb(255,255,255)", "coverable, not covered"},
      {Css(kUnreachable), "free floor the body cannot reach"},
      {"rgb(0,0,0)", "walls, obstacles, outside"}};
  std::vector<report::LegendEntry> path_legend = {
      {"rgb(150,215,190)", "covered by one path segment's footprint"},
      {"rgb(30,110,70)", "by several (darker: more; consecutive footprints overlap)"}};
  path_legend.insert(path_legend.end(), floor_legend.begin(), floor_legend.end());
  std::vector<report::LegendEntry> appearance_legend = {
      {"rgb(150,215,190)", "covered: under the robot's silhouette in some frame"}};
  appearance_legend.insert(appearance_legend.end(), floor_legend.begin(),
                           floor_legend.end());
  html += Figure("path-composite", images.path_composite, "path_composite.png",
                 "Path composite: the footprint swept along the tracked path (C is "
                 "computed exactly from this sweep; the image draws it)",
                 std::move(path_legend));
  html += Figure("appearance-composite", images.appearance_composite,
                 "appearance_composite.png",
                 "Appearance composite: the robot segmented in every frame where it was "
                 "tracked (by colour and grey against the background, shadows left "
                 "out), placed on the floor, united",
                 std::move(appearance_legend));
  html += Figure("disagreement", images.disagreement, "disagreement.png",
                 "Where the composites disagree",
                 {{"rgb(120,200,120)", "both"},
                  {"rgb(40,120,220)", "path composite only"},
                  {"rgb(220,40,40)", "appearance composite only"},
                  {"rgb(255,255,255)", "neither"},
                  {"rgb(0,0,0)", "off the free floor"}});
  html += "</div>\n";

  html += "<h2>Inputs</h2>\n" + InputsTable(m);
  html += "<h2>Files</h2>\n<ul class=\"files\">\n";
  for (const char* f : {"metrics.json", "path.csv", "path_composite.png",
                        "appearance_composite.png", "disagreement.png", "heat_map.png"}) {
    html += fmt::format("<li><a href=\"{0}\">{0}</a></li>\n", f);
  }
  html += "</ul>\n";
  html += report::ChartLibraryHtml();
  return html + report::PageEnd();
}

}  // namespace topocover
