// A tracked path in image pixels, and its path on the floor: each frame's pixel
// projected onto the plane of the robot's tracked top, short losses bridged.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/core/geometry.h"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace topocover {

// One frame of a tracked path: the robot's pixel (nullopt where it was lost) and
// its standard error from the tracker's fit.
struct ImagePathPoint {
  std::optional<Point2d> px;
  double sigma_px = 0.0;
};

// The runs [begin, end) of at most `max_gap` frames without a position that have a
// position on both sides: the gaps a bridge fills.
std::vector<std::pair<std::size_t, std::size_t>> ShortGaps(const std::vector<bool>& seen,
                                                           std::size_t max_gap);

// Fills each of the short gaps by a straight line at constant speed (the robot went
// on moving); longer runs, and losses at either end, stay gaps.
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
