// Occupancy images as environments: PNG or PGM floor plans, and ROS map_server
// YAML files. A cell is an obstacle when any pixel it overlaps is not free, so a
// resampled plan never opens a passage the plan does not have.
#pragma once

#include "topocover/core/error.h"
#include "topocover/gridworld/world_map.h"

#include <string>

namespace topocover {

struct OccupancyImageOptions {
  // Metres per pixel of the image.
  double resolution_m = 0.05;
  // Metres per simulator cell. Default: the Khepera's 55 mm body diameter.
  double cell_size_m = 0.055;
  // A pixel is free when its grey value is at least this (0..255).
  int free_threshold = 250;

  bool IsValid(std::string* error) const;
};

// Reads an 8- or 16-bit grey or colour PNG/PGM (colour is converted to grey; 16-bit
// values are scaled to 0..255). An unreadable or empty image is an Error naming it.
Result<WorldMap> LoadOccupancyImage(const std::string& path,
                                    const OccupancyImageOptions& options = {});

// Reads a ROS map_server YAML file (image, resolution, negate, occupied_thresh,
// free_thresh; mode trinary). A pixel is free when map_server would call it free
// (occupancy probability below free_thresh); occupied and unknown pixels are
// obstacles. The image path is relative to the YAML file's folder.
Result<WorldMap> LoadRosMapYaml(const std::string& path, double cell_size_m = 0.055);

}  // namespace topocover
