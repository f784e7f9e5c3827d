#include "topocover/evaluation/swept_region.h"

#include <array>
#include <cmath>

namespace topocover {
namespace {

// The rectangle's corners centred at `c` with its length along `heading` (unit).
std::array<Point2d, 4> Placement(const Point2d& c, const Point2d& heading,
                                 const Footprint& f) {
  const double hl = 0.5 * f.length_mm, hw = 0.5 * f.width_mm;
  const Point2d along{hl * heading.x, hl * heading.y};
  const Point2d across{-hw * heading.y, hw * heading.x};
  return {Point2d{c.x + along.x + across.x, c.y + along.y + across.y},
          Point2d{c.x - along.x + across.x, c.y - along.y + across.y},
          Point2d{c.x - along.x - across.x, c.y - along.y - across.y},
          Point2d{c.x + along.x - across.x, c.y + along.y - across.y}};
}

std::vector<std::vector<Point2d>> Runs(const std::vector<std::optional<Point2d>>& path) {
  std::vector<std::vector<Point2d>> runs;
  std::vector<Point2d> run;
  for (const std::optional<Point2d>& p : path) {
    if (!p) {
      if (!run.empty()) runs.push_back(std::move(run));
      run.clear();
      continue;
    }
    if (run.empty() || !(run.back() == *p)) run.push_back(*p);
  }
  if (!run.empty()) runs.push_back(std::move(run));
  return runs;
}

}  // namespace

FloorRegion SweptRegion(const std::vector<std::optional<Point2d>>& path,
                        const Footprint& f, double tol) {
  std::vector<FloorRegion> parts;
  if (f.shape == Footprint::Shape::kDisc) {
    // Each run in pieces of kPiece segments (sharing their ends), united by GEOS's
    // cascaded union: one buffer of a long path that crosses itself is slower.
    constexpr std::size_t kPiece = 128;
    for (const std::vector<Point2d>& run : Runs(path)) {
      for (std::size_t a = 0; a < run.size(); a += kPiece) {
        const std::size_t b = std::min(run.size(), a + kPiece + 1);
        parts.push_back(FloorRegion::PolylineSweep(
            std::vector<Point2d>(run.begin() + a, run.begin() + b), 0.5 * f.diameter_mm,
            tol));
        if (b == run.size()) break;
      }
    }
    return FloorRegion::UnionOf(parts);
  }
  Point2d heading{1, 0};
  for (const std::vector<Point2d>& run : Runs(path)) {
    if (run.size() == 1) {
      const auto c = Placement(run[0], heading, f);
      parts.push_back(FloorRegion::Polygon({c.begin(), c.end()}));
      continue;
    }
    for (std::size_t k = 0; k + 1 < run.size(); ++k) {
      const double len = Distance(run[k], run[k + 1]);
      heading = {(run[k + 1].x - run[k].x) / len, (run[k + 1].y - run[k].y) / len};
      const auto a = Placement(run[k], heading, f), b = Placement(run[k + 1], heading, f);
      std::vector<Point2d> pts(a.begin(), a.end());
      pts.insert(pts.end(), b.begin(), b.end());
      parts.push_back(FloorRegion::ConvexHull(pts));
    }
  }
  return FloorRegion::UnionOf(parts);
}

}  // namespace topocover
