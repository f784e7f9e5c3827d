// Cameras in OpenCV's FileStorage YAML, with OpenCV's own key names, so OpenCV
// programs read our files and we theirs (e.g. opencv-doc's left_intrinsics.yml).
#pragma once

#include "topocover/calibration/camera_model.h"
#include "topocover/core/error.h"

#include <string>
#include <vector>

namespace topocover {

struct CameraYamlExtras {
  double avg_reprojection_error = -1.0;  // written when >= 0
  std::vector<double> per_view_reprojection_errors;
  std::vector<double> sigma;  // standard deviations fx, fy, cx, cy, k1, k2, p1, p2, k3
};

// Reads camera_matrix (3 x 3), distortion_coefficients (4, 5, 8 or more: the first 5
// are used; missing ones are 0), image_width, image_height. Errors name the file and
// the missing or malformed key.
Result<CameraIntrinsics> ReadCameraYaml(const std::string& path);

Status WriteCameraYaml(const std::string& path, const CameraIntrinsics& camera,
                       const CameraYamlExtras& extras = {});

}  // namespace topocover
