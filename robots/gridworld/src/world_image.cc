#include "topocover/gridworld/world_image.h"

#include "png_file.h"
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace topocover {

Status WriteWorldImage(const std::string& path, const GridWorld& world,
                       const Grid<std::uint32_t>& visits,
                       const std::vector<CellIndex>& path_cells,
                       const WorldImageOptions& options) {
  const int w = world.width(), h = world.height();
  int s = options.pixels_per_cell;
  if (s <= 0) s = std::clamp(800 / std::max(w, h), 1, 16);
  cv::Mat image(h * s, w * s, CV_8UC3);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      cv::Vec3b colour;
      if (world.IsObstacle({i, j})) {
        colour = {0, 0, 0};
      } else if (const std::uint32_t v = visits(i, j); v > 0) {
        // Green-blue, darker with each visit, saturating at 6 visits.
        const int k = static_cast<int>(std::min<std::uint32_t>(v, 6));
        colour =
            cv::Vec3b(static_cast<uchar>(230 - 30 * k), static_cast<uchar>(250 - 25 * k),
                      static_cast<uchar>(190 - 30 * k));
      } else if (world.IsStandable({i, j})) {
        colour = {255, 255, 255};
      } else {
        colour = {215, 215, 215};
      }
      // Row 0 of the image is the grid's north edge.
      image(cv::Rect(i * s, (h - 1 - j) * s, s, s)).setTo(colour);
    }
  }
  if (options.draw_path && s >= 3 && path_cells.size() > 1) {
    std::vector<cv::Point> points;
    points.reserve(path_cells.size());
    for (const CellIndex& c : path_cells) {
      points.emplace_back(c.i * s + s / 2, (h - 1 - c.j) * s + s / 2);
    }
    cv::polylines(image, points, false, cv::Scalar(40, 40, 220), 1, cv::LINE_AA);
    cv::circle(image, points.back(), std::max(1, s / 2), cv::Scalar(0, 0, 200), -1,
               cv::LINE_AA);
  }
  return WritePngFile(path, image);
}

}  // namespace topocover
