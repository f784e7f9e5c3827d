// The map view (source thesis, section 6.2, figure 6.6): the topological map drawn
// over a faint copy of the world, nodes at their estimated positions (shape and
// colour by kind, the tag above; where several share a cell, the lowest tag),
// edges coloured by kind.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"
#include "topocover/gridworld/grid_world.h"

#include <string>
#include <vector>

namespace topocover {

// The map as drawn: nodes and edges by tag, positions in world cells.
struct MapImageNode {
  int tag = 0;
  std::string kind;  // obstacle, joint, uncovered, free
  Point2d position;
};
struct MapImageEdge {
  int source_tag = 0, target_tag = 0;
  std::string kind;  // open, vertical, north, south
};

struct MapImageOptions {
  // Pixels per cell; 0 picks as for the world view.
  int pixels_per_cell = 0;
  // Draw the tags (only when pixels_per_cell >= 8, where they stay readable).
  bool draw_tags = true;
};

Status WriteMapImage(const std::string& path, const GridWorld& world,
                     const std::vector<MapImageNode>& nodes,
                     const std::vector<MapImageEdge>& edges,
                     const MapImageOptions& options = {});

}  // namespace topocover
