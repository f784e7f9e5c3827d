// Publication figures drawn by gnuplot (Debian's gnuplot-nox): a figure's data and
// its gnuplot script are written beside the PNG and PDF it renders, so a user can
// restyle it and draw it again (`gnuplot STEM.gp`).
#pragma once

#include "topocover/core/error.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace topocover::cli {

struct FigureSeries {
  // kBox: a box plot of the y values (median, quartiles, whiskers to 1.5 IQR,
  // outliers as points) standing at x[0], labelled on the x axis by its title.
  enum class Style { kPoints, kLine, kBox };
  std::string title;  // the legend's entry; empty: none
  Style style = Style::kPoints;
  std::vector<double> x, y;  // the same length (a box: x[0] its place, repeated)
  int colour = 0;            // gnuplot's line type, 1, 2, ...; 0: the series' own
  bool dashed = false;       // kLine: dashed and thinner
};

struct Figure {
  std::string title;
  std::string x_label;  // with its unit, e.g. "reachable cells"
  std::string y_label;
  std::vector<FigureSeries> series;
  std::optional<std::pair<double, double>> y_range;  // gnuplot's own when unset
  bool legend = true;

  bool IsValid(std::string* error) const;
};

// Writes STEM.dat (one block per series), STEM.gp and, through gnuplot, STEM.png
// (1200 x 800) and STEM.pdf. Errors name the file, or say gnuplot is missing.
Status DrawFigure(const Figure& figure, const std::string& stem);

}  // namespace topocover::cli
