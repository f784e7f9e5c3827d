// The floor a robot's footprint sweeps along its path, as an exact region (floor mm):
// the covered area of C. Missing positions (nullopt: the robot not seen) break the
// path; each unbroken run is swept on its own.
//  - A disc of radius r sweeps the points within r of the run's polyline (its buffer,
//    round ends and joins); a run of one position is the disc there.
//  - A rectangle moving along a segment with its length along the motion sweeps the
//    convex hull of its placements at the segment's two ends; a robot standing still
//    keeps the heading of its last move (east before the first).
#pragma once

#include "topocover/evaluation/floor_region.h"
#include "topocover/evaluation/footprint.h"

#include <optional>
#include <vector>

namespace topocover {

FloorRegion SweptRegion(const std::vector<std::optional<Point2d>>& path_mm,
                        const Footprint& footprint, double arc_tolerance_mm);

}  // namespace topocover
