// The part of the floor a calibrated camera sees, as a region (floor mm): for
// checking that the coverable floor is in view before a video's C is trusted.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/evaluation/floor_region.h"

namespace topocover {

struct CameraViewOptions {
  int directions = 720;         // rays out from the floor point under the centre
  double step_mm = 5.0;         // march step along a ray (then bisection, 0.01 mm)
  double max_range_mm = 20000;  // how far a ray goes at most
};

// The floor seen from the floor point under the image's centre outwards: along each
// ray, as far as the pixel stays in the frame and keeps moving away from the centre
// (where it turns back, a fitted lens model is past what it describes: a floor
// calibration's radial terms fold over beyond its points). Star-shaped around that
// point; empty when the centre's ray misses the floor.
FloorRegion CameraView(const FloorCalibration& floor,
                       const CameraViewOptions& options = {});

}  // namespace topocover
