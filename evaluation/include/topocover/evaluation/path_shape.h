// Whether two recordings of a path are the same run, without a common clock: both
// are resampled at equal steps of their own arc length, the second is moved onto the
// first by the best rotation and translation (least squares), and what is left is the
// RMS distance between corresponding samples. A robot's odometry (in its start
// frame) and its path on the floor (from a video or a truth) of one run give a few
// millimetres; two different runs give a large fraction of the arena.
#pragma once

#include "topocover/core/geometry.h"

#include <optional>
#include <vector>

namespace topocover {

// Resampled at `samples` points; nullopt when either path has fewer than two
// distinct points.
std::optional<double> AlignedPathRms(const std::vector<Point2d>& a,
                                     const std::vector<Point2d>& b, int samples = 200);

}  // namespace topocover
