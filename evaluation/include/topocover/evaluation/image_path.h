// A tracked path in image pixels, and its path on the floor: each frame's pixel
// projected onto the plane of the robot's tracked top, short losses bridged.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/core/geometry.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace topocover {

// One frame of a tracked path: the robot's pixel (nullopt where it was lost) and
// its standard error from the tracker's fit.
struct ImagePathPoint {
  std::optional<Point2d> px;
  double sigma_px = 0.0;
};

// Fills each run of at most `max_gap` lost frames between two positions by a
// straight line at constant speed (the robot went on moving); longer runs, and
// losses at either end, stay gaps.
void BridgeGaps(std::vector<std::optional<Point2d>>* path, std::size_t max_gap);

// The frames' floor positions under the calibration at `height_mm`, gaps of at most
// `max_gap` frames bridged.
std::vector<std::optional<Point2d>> FloorPath(const std::vector<ImagePathPoint>& path,
                                              const FloorCalibration& floor,
                                              double height_mm, std::size_t max_gap);

// The length of a path's runs (mm): the sum of the steps between consecutive
// positions.
double PathLength(const std::vector<std::optional<Point2d>>& path);

}  // namespace topocover
