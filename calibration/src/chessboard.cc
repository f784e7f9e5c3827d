#include "topocover/calibration/chessboard.h"

#include <fmt/core.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>

namespace topocover {

bool BoardSpec::IsValid(std::string* error) const {
  if (cols < 2 || rows < 2 || cols > 100 || rows > 100) {
    if (error) *error = "a board needs 2 to 100 inner corners each way (e.g. 9x6)";
    return false;
  }
  if (!(square_mm >= 0.01 && square_mm <= 10000)) {
    if (error) *error = "the square size must be 0.01 to 10000 mm";
    return false;
  }
  return true;
}

std::vector<Point3d> BoardPoints(const BoardSpec& board) {
  std::vector<Point3d> points;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c)
      points.push_back({c * board.square_mm, r * board.square_mm, 0.0});
  }
  return points;
}

Result<ChessboardView> FindChessboard(const std::string& path, const BoardSpec& board) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{"no such image file", path};
  cv::Mat grey;
  try {
    grey = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot decode image: ") + e.what(), path};
  }
  if (grey.empty()) return Error{"cannot decode image", path};
  // A board's corners need pixels between them: a square of 4 pixels at the least.
  const cv::Size size(board.cols, board.rows);
  if (grey.cols < 4 * (board.cols + 1) || grey.rows < 4 * (board.rows + 1)) {
    return Error{fmt::format("the image is {} x {} pixels, too small for a {}x{} board "
                             "(at least {} x {})",
                             grey.cols, grey.rows, board.cols, board.rows,
                             4 * (board.cols + 1), 4 * (board.rows + 1)),
                 path};
  }
  std::vector<cv::Point2f> corners;
  bool found = false;
  try {
    found = cv::findChessboardCorners(
        grey, size, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot search the image for the board: ") + e.what(), path};
  }
  if (!found) {
    return Error{"no " + std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                     " board found",
                 path};
  }
  cv::cornerSubPix(
      grey, corners, cv::Size(11, 11), cv::Size(-1, -1),
      cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
  ChessboardView view;
  view.source = path;
  view.width = grey.cols;
  view.height = grey.rows;
  for (const cv::Point2f& p : corners) view.corners.push_back({p.x, p.y});
  return view;
}

Result<BoardSpec> ParseBoardSpec(const std::string& corners, double square_mm) {
  BoardSpec b;
  b.square_mm = square_mm;
  int consumed = 0;
  if (std::sscanf(corners.c_str(), "%dx%d%n", &b.cols, &b.rows, &consumed) != 2 ||
      consumed != static_cast<int>(corners.size())) {
    return Error{"expected inner corners as COLSxROWS (e.g. 9x6), got '" + corners + "'",
                 ""};
  }
  std::string why;
  if (!b.IsValid(&why)) return Error{why, ""};
  return b;
}

ChessboardViews FindChessboards(const std::vector<std::string>& images,
                                const BoardSpec& board) {
  ChessboardViews out;
  for (const std::string& f : images) {
    Result<ChessboardView> v = FindChessboard(f, board);
    if (!v) {
      out.skipped.push_back(v.error().ToString());
    } else if (!out.views.empty() &&
               (v->width != out.views[0].width || v->height != out.views[0].height)) {
      out.skipped.push_back(f + ": size " + std::to_string(v->width) + " x " +
                            std::to_string(v->height) + " differs from the first view's");
    } else {
      out.views.push_back(std::move(*v));
    }
  }
  return out;
}

}  // namespace topocover
