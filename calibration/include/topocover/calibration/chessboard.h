// Chessboard views: the board's inner corners found in an image (OpenCV's detector,
// then sub-pixel refinement) and their positions on the board.
#pragma once

#include "topocover/calibration/camera_model.h"
#include "topocover/core/error.h"

#include <string>
#include <vector>

namespace topocover {

struct BoardSpec {
  int cols = 9;             // inner corners per row
  int rows = 6;             // inner corners per column
  double square_mm = 25.0;  // side of one square

  bool IsValid(std::string* error) const;
};

// Inner corners on the board plane (z = 0), row by row, in millimetres, in the
// order OpenCV's detector returns them.
std::vector<Point3d> BoardPoints(const BoardSpec& board);

struct ChessboardView {
  std::string source;  // the image's path
  int width = 0, height = 0;
  std::vector<Point2d> corners;  // pixels, BoardPoints order
};

// Reads an image and finds the board. An unreadable image is an Error; an image
// without the board is an Error whose message starts "no 9x6 board".
Result<ChessboardView> FindChessboard(const std::string& image_path,
                                      const BoardSpec& board);

// A board's inner corners as "COLSxROWS" (e.g. "9x6"), with its square side.
Result<BoardSpec> ParseBoardSpec(const std::string& corners, double square_mm);

// The views of `images` that show the board, all of the first one's size; each image
// left out is named in `skipped` with the reason.
struct ChessboardViews {
  std::vector<ChessboardView> views;
  std::vector<std::string> skipped;
};
ChessboardViews FindChessboards(const std::vector<std::string>& images,
                                const BoardSpec& board);

}  // namespace topocover
