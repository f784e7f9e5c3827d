// A figure drawn by gnuplot: the PNG and the PDF are written, the script beside them
// names the axes and the legend and draws them again; a malformed figure or a missing
// gnuplot is an error naming why.
#include "gnuplot_figure.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

std::string Text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Figure Line() {
  Figure f;
  f.title = "a line";
  f.x_label = "time (s)";
  f.y_label = "coverage C (%)";
  f.series = {{"runs", FigureSeries::Style::kPoints, {0, 1, 2}, {0, 40, 80}},
              {"fit: C = 40 t", FigureSeries::Style::kLine, {0, 2}, {0, 80}}};
  return f;
}

TEST(GnuplotFigure, WritesAPngAPdfAndTheScriptThatDrawsThem) {
  const fs::path dir = fs::temp_directory_path() / "topocover_figure";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_TRUE(DrawFigure(Line(), (dir / "line").string()));
  const cv::Mat png = cv::imread((dir / "line.png").string());
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 1200);
  EXPECT_EQ(png.rows, 800);
  EXPECT_EQ(Text(dir / "line.pdf").substr(0, 5), "%PDF-");
  const std::string script = Text(dir / "line.gp");
  EXPECT_NE(script.find("set xlabel 'time (s)'"), std::string::npos);
  EXPECT_NE(script.find("set ylabel 'coverage C (%)'"), std::string::npos);
  EXPECT_NE(script.find("title 'fit: C = 40 t'"), std::string::npos);
  // The data: one block per series, the points as given.
  EXPECT_NE(Text(dir / "line.dat").find("# runs\n0 0\n1 40\n2 80\n"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "line.log"));  // kept only when gnuplot fails
  // The script draws the figure again from its own folder.
  fs::remove(dir / "line.png");
  const std::string again = "cd '" + dir.string() + "' && gnuplot line.gp";
  ASSERT_EQ(std::system(again.c_str()), 0);
  EXPECT_TRUE(fs::exists(dir / "line.png"));
}

TEST(GnuplotFigure, AMalformedFigureIsRefused) {
  Figure f = Line();
  f.series[0].y.pop_back();
  Status s = DrawFigure(f, (fs::temp_directory_path() / "bad").string());
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("'runs' has 3 x values and 2 y values"),
            std::string::npos);
  f = Line();
  f.series.clear();
  EXPECT_FALSE(DrawFigure(f, (fs::temp_directory_path() / "bad").string()));
  f = Line();
  f.y_range = std::make_pair(1.0, 0.0);
  EXPECT_FALSE(DrawFigure(f, (fs::temp_directory_path() / "bad").string()));
}

TEST(GnuplotFigure, AMissingGnuplotIsNamed) {
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent", 1);
  Status s = DrawFigure(Line(), (fs::temp_directory_path() / "nognuplot").string());
  setenv("PATH", path.c_str(), 1);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("gnuplot is not installed"), std::string::npos);
}

}  // namespace
}  // namespace topocover::cli
