#include "topocover/evaluation/image_path.h"

namespace topocover {

std::vector<std::pair<std::size_t, std::size_t>> ShortGaps(const std::vector<bool>& seen,
                                                           std::size_t max_gap) {
  std::vector<std::pair<std::size_t, std::size_t>> gaps;
  for (std::size_t k = 1; k < seen.size();) {
    if (seen[k] || !seen[k - 1]) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < seen.size() && !seen[e]) ++e;
    if (e < seen.size() && e - k <= max_gap) gaps.emplace_back(k, e);
    k = e;
  }
  return gaps;
}

void BridgeGaps(std::vector<std::optional<Point2d>>* path, std::size_t max_gap) {
  std::vector<std::optional<Point2d>>& p = *path;
  std::vector<bool> seen(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) seen[k] = p[k].has_value();
  for (const auto& [begin, end] : ShortGaps(seen, max_gap)) {
    const Point2d from = *p[begin - 1], to = *p[end];
    for (std::size_t m = begin; m < end; ++m) {
      const double t =
          static_cast<double>(m - begin + 1) / static_cast<double>(end - begin + 1);
      p[m] = Point2d{from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)};
    }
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
