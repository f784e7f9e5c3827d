// The floor calibration's fitted parameters as a vector (floor.cc fits them,
// floor_uncertainty.cc propagates their covariance): planar f, cx, cy, k1, k2, the
// rotation and the translation; pose the rotation and the translation.
#pragma once

#include "topocover/calibration/floor.h"

#include <vector>

namespace topocover::floor_params {

FloorCalibration FromParams(FloorModel model, const CameraIntrinsics& camera,
                            const double* p);
std::vector<double> ToParams(const FloorCalibration& f);

}  // namespace topocover::floor_params
