// Rectification: warp a camera frame onto a metric image of the floor, so that an
// area in the image is an area on the floor (composites, coverage from video).
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/core/error.h"

#include <opencv2/core.hpp>

namespace topocover {

struct RectifyOptions {
  // Floor millimetres per output pixel.
  double mm_per_px = 2.0;
  // The floor rectangle to cover, in mm: output column 0 is min_mm.x, row 0 is
  // max_mm.y (north up).
  Point2d min_mm{-500, -500};
  Point2d max_mm{500, 500};

  bool IsValid(std::string* error) const;
};

// The output pixel of a floor point, and back.
Point2d FloorToRectified(const RectifyOptions& options, const Point2d& floor_mm);
Point2d RectifiedToFloor(const RectifyOptions& options, const Point2d& pixel);

// For every output pixel, the source pixel it samples (CV_32FC2), for cv::remap: the
// pixel of the point `height_mm` above that floor point (a robot's top, to place what
// is seen of it over the floor it covers).
Result<cv::Mat> RectificationMap(const FloorCalibration& floor,
                                 const RectifyOptions& options, double height_mm = 0.0);

// Warps `frame` (bilinear); pixels whose floor point the camera does not see are 0.
Result<cv::Mat> RectifyFrame(const cv::Mat& frame, const FloorCalibration& floor,
                             const RectifyOptions& options);

}  // namespace topocover
