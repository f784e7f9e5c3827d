// Interactive line charts in a self-contained page, drawn by uPlot (a charting
// library from the npm registry, embedded at build time): zoom by dragging, values
// under the cursor, series shown or hidden from the legend. A chart is a block of
// JSON in the page; the library and the code that draws every chart from its block
// are inlined once (ChartLibraryHtml).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace topocover::report {

struct ChartSeries {
  std::string label;
  // [x, y] in order of x; a y of nullopt is a gap in the line.
  std::vector<std::pair<double, std::optional<double>>> points;
  std::string colour = "#1f77b4";  // CSS colour
  bool points_only = false;        // markers, no line (events such as lost frames)
  bool dashed = false;
};

struct LineChart {
  std::string id;  // the chart's element id: letters, digits, '-' and '_'
  std::string title;
  std::string x_label, y_label;  // with their units, e.g. "time (s)"
  std::vector<ChartSeries> series;
  // The y axis's range; unset: from the data.
  std::optional<double> y_min, y_max;

  // An id as above, at least one series, every number finite.
  bool IsValid(std::string* error) const;
};

// The chart's <figure> (title as its caption) and its data block. `chart` must be
// valid (checked: an invalid chart is a programming error).
std::string ChartHtml(const LineChart& chart);

// uPlot's script and style, its licence notice, and the code that draws the page's
// charts: once per page, after the last chart and before PageEnd.
std::string ChartLibraryHtml();

}  // namespace topocover::report
