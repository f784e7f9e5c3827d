#include "topocover/evaluation/image_path.h"

namespace topocover {

void BridgeGaps(std::vector<std::optional<Point2d>>* path, std::size_t max_gap) {
  std::vector<std::optional<Point2d>>& p = *path;
  for (std::size_t k = 0; k < p.size();) {
    if (p[k] || k == 0 || !p[k - 1]) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < p.size() && !p[e]) ++e;
    if (e < p.size() && e - k <= max_gap) {
      const Point2d from = *p[k - 1], to = *p[e];
      for (std::size_t m = k; m < e; ++m) {
        const double t = static_cast<double>(m - k + 1) / static_cast<double>(e - k + 1);
        p[m] = Point2d{from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)};
      }
    }
    k = e;
  }
}

std::vector<std::optional<Point2d>> FloorPath(const std::vector<ImagePathPoint>& path,
                                              const FloorCalibration& floor,
                                              double height_mm, std::size_t max_gap) {
  std::vector<std::optional<Point2d>> out;
  out.reserve(path.size());
  for (const ImagePathPoint& p : path)
    out.push_back(p.px ? ImageToFloor(floor, *p.px, height_mm) : std::nullopt);
  BridgeGaps(&out, max_gap);
  return out;
}

double PathLength(const std::vector<std::optional<Point2d>>& path) {
  double length = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    if (path[k] && path[k - 1]) length += Distance(*path[k - 1], *path[k]);
  }
  return length;
}

}  // namespace topocover
