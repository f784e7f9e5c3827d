#include "gnuplot_figure.h"

#include "topocover/core/text_file.h"

#include <fcntl.h>
#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace topocover::cli {
namespace {

// A string as a gnuplot single-quoted literal.
std::string Quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string Script(const Figure& f, const std::string& data, const std::string& stem) {
  std::string plot, xtics;
  for (std::size_t k = 0; k < f.series.size(); ++k) {
    const FigureSeries& s = f.series[k];
    std::string with, using_ = "1:2";
    switch (s.style) {
      case FigureSeries::Style::kLine:
        with = s.dashed ? "with lines linewidth 1 dashtype 2" : "with lines linewidth 2";
        break;
      case FigureSeries::Style::kPoints:
        with = "with points pointtype 7 pointsize 0.6";
        break;
      case FigureSeries::Style::kBox:
        using_ = fmt::format("({}):2", s.x.front());
        with = "with boxplot";
        xtics += fmt::format("{}{} {}", xtics.empty() ? "" : ", ", Quoted(s.title),
                             s.x.front());
        break;
    }
    if (s.colour > 0) with += fmt::format(" linetype {}", s.colour);
    plot += fmt::format("{}{} index {} using {} {} {}", k ? ", \\\n     " : "",
                        Quoted(data), k, using_, with,
                        s.title.empty() || s.style == FigureSeries::Style::kBox
                            ? std::string("notitle")
                            : "title " + Quoted(s.title));
  }
  std::string range;
  if (f.y_range)
    range = fmt::format("set yrange [{}:{}]\n", f.y_range->first, f.y_range->second);
  if (!xtics.empty()) {
    double hi = 1;
    for (const FigureSeries& s : f.series) hi = std::max(hi, s.x.front());
    range += fmt::format("set xrange [0.5:{}]\n", hi + 0.5);
    range +=
        "set style boxplot outliers pointtype 7\nset style fill solid 0.3 border\n"
        "set xtics (" +
        xtics + ")\n";
  }
  const std::string body =
      fmt::format("set title {}\nset xlabel {}\nset ylabel {}\nset grid\n{}\n{}plot {}\n",
                  Quoted(f.title), Quoted(f.x_label), Quoted(f.y_label),
                  f.legend ? "set key top left box opaque" : "unset key", range, plot);
  return fmt::format(
      "# Drawn by topocover; run `gnuplot {}` to draw it again.\n"
      "set terminal pngcairo noenhanced size 1200,800 font 'DejaVu Sans,16'\nset output "
      "{}\n{}"
      "set terminal pdfcairo noenhanced size 6in,4in font 'DejaVu Sans,10'\nset output "
      "{}\n{}",
      stem + ".gp", Quoted(stem + ".png"), body, Quoted(stem + ".pdf"), body);
}

}  // namespace

bool Figure::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (series.empty()) return fail("a figure needs at least one series");
  for (const FigureSeries& s : series) {
    if (s.x.size() != s.y.size())
      return fail("series '" + s.title + "' has " + std::to_string(s.x.size()) +
                  " x values and " + std::to_string(s.y.size()) + " y values");
    if (s.x.empty()) return fail("series '" + s.title + "' is empty");
  }
  if (y_range && !(y_range->first < y_range->second))
    return fail("the y range must run upwards");
  return true;
}

Status DrawFigure(const Figure& figure, const std::string& stem) {
  if (std::string why; !figure.IsValid(&why)) return Error{why, stem};
  const std::string data = stem + ".dat", script = stem + ".gp";
  std::string points;
  for (const FigureSeries& s : figure.series) {
    points += "# " + s.title + "\n";
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (std::isfinite(s.x[k]) && std::isfinite(s.y[k]))
        points += fmt::format("{:.9g} {:.9g}\n", s.x[k], s.y[k]);
    }
    points += "\n\n";
  }
  if (Status w = WriteTextFile(data, points); !w) return w;
  // Names relative to the script's folder, where gnuplot runs.
  const std::string name = std::filesystem::path(stem).filename().string();
  if (Status w = WriteTextFile(script, Script(figure, name + ".dat", name)); !w) return w;
  // gnuplot's messages go to STEM.log, kept only when it fails.
  const std::string log = stem + ".log";
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // gnuplot runs in the figure's folder: the script names its files from there.
  const std::filesystem::path folder = std::filesystem::path(stem).parent_path();
  if (!folder.empty()) posix_spawn_file_actions_addchdir_np(&files, folder.c_str());
  std::string arg0 = "gnuplot", arg1 = std::filesystem::path(script).filename().string();
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &files, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) {
    std::filesystem::remove(log);
    return Error{"gnuplot is not installed (Debian: apt-get install gnuplot-nox)",
                 script};
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    // gnuplot echoes the line it stopped at, then says why: the last line.
    std::string line, last;
    while (std::getline(in, line)) {
      if (!line.empty()) last = line;
    }
    return Error{
        "gnuplot failed" + (last.empty() ? "" : ": " + last) + " (see " + log + ")",
        script};
  }
  std::filesystem::remove(log);
  return OkStatus();
}

}  // namespace topocover::cli
