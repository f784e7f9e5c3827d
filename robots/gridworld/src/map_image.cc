#include "topocover/gridworld/map_image.h"

#include "png_file.h"
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>

namespace topocover {
namespace {

cv::Scalar EdgeColour(const std::string& kind) {
  if (kind == "vertical") return {200, 120, 0};  // blue
  if (kind == "north") return {0, 140, 255};     // orange
  if (kind == "south") return {0, 0, 200};       // red
  return {0, 160, 0};                            // open: green
}

cv::Scalar NodeColour(const std::string& kind) {
  if (kind == "obstacle") return {40, 40, 40};
  if (kind == "joint") return {180, 0, 180};
  if (kind == "uncovered") return {0, 200, 255};
  return {160, 160, 160};  // free
}

}  // namespace

Status WriteMapImage(const std::string& path, const GridWorld& world,
                     const std::vector<MapImageNode>& nodes,
                     const std::vector<MapImageEdge>& edges,
                     const MapImageOptions& options) {
  const int w = world.width(), h = world.height();
  int s = options.pixels_per_cell;
  if (s <= 0) s = std::clamp(800 / std::max(w, h), 1, 16);
  cv::Mat image(h * s, w * s, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (world.IsObstacle({i, j})) {
        image(cv::Rect(i * s, (h - 1 - j) * s, s, s)).setTo(cv::Scalar(200, 200, 200));
      }
    }
  }
  auto px = [&](const Point2d& p) {
    return cv::Point(static_cast<int>(p.x * s + s / 2.0),
                     static_cast<int>((h - 1 - p.y) * s + s / 2.0));
  };
  std::map<int, Point2d> at;
  for (const MapImageNode& n : nodes) at[n.tag] = n.position;
  const int thick = std::max(1, s / 6);
  for (const MapImageEdge& e : edges) {
    if (!at.count(e.source_tag) || !at.count(e.target_tag)) continue;
    cv::line(image, px(at[e.source_tag]), px(at[e.target_tag]), EdgeColour(e.kind), thick,
             cv::LINE_AA);
  }
  // Lowest tag per cell, drawn once.
  std::map<std::pair<int, int>, const MapImageNode*> first;
  for (const MapImageNode& n : nodes) {
    const auto key =
        std::make_pair(static_cast<int>(n.position.x), static_cast<int>(n.position.y));
    if (!first.count(key) || n.tag < first[key]->tag) first[key] = &n;
  }
  const int radius = std::max(2, s / 3);
  for (const auto& [key, n] : first) {
    const cv::Point c = px(n->position);
    if (n->kind == "uncovered") {
      cv::rectangle(image, c - cv::Point(radius, radius), c + cv::Point(radius, radius),
                    NodeColour(n->kind), cv::FILLED);
    } else {
      cv::circle(image, c, radius, NodeColour(n->kind), cv::FILLED, cv::LINE_AA);
    }
    if (options.draw_tags && s >= 8) {
      cv::putText(image, std::to_string(n->tag), c + cv::Point(-radius, -radius - 2),
                  cv::FONT_HERSHEY_PLAIN, 0.7, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
  }
  return WritePngFile(path, image);
}

}  // namespace topocover
