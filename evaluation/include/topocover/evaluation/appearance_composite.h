// The appearance composite (our reading of the thesis's section 7.4): the robot
// segmented in every frame against the background model (pixels that differ by
// more than a threshold, cleaned by a morphological opening), warped onto the
// metric floor raster and united over the video. Streaming.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/calibration/rectify.h"
#include "topocover/core/error.h"

#include <opencv2/core.hpp>

#include <string>

namespace topocover {

struct AppearanceOptions {
  int threshold = 25;  // grey levels of difference to the background
  int open_px = 2;     // radius of the opening that removes noise
  bool IsValid(std::string* error) const;
};

// The union being built frame by frame: each frame's foreground (its difference to
// the background, thresholded and opened) is united in the image, and the union is
// warped onto the floor once (nearest neighbour: the same as uniting warped masks).
class AppearanceAccumulator {
 public:
  explicit AppearanceAccumulator(const AppearanceOptions& options = {});
  // `grey` and `background`: 8-bit grey of one size. Errors on a frame of another
  // size than the first.
  Status Add(const cv::Mat& grey, const cv::Mat& background);
  // Gated by the track: only the foreground region that holds the tracked centre
  // (`centre_px`, the robot's image radius `radius_px`), looked for within 2.5 radii
  // of it; an occluder or a shadow elsewhere in the frame is not counted. Frames where
  // the robot was lost are not to be added.
  Status AddTracked(const cv::Mat& grey, const cv::Mat& background,
                    const Point2d& centre_px, double radius_px);
  // CV_8U on `raster`, 255 where the robot was seen at least once.
  Result<cv::Mat> Composite(const FloorCalibration& floor,
                            const RectifyOptions& raster) const;

 private:
  Status Check(const cv::Mat& grey, const cv::Mat& background);
  AppearanceOptions options_;
  cv::Mat kernel_, united_, diff_, mask_, fill_;
};

// `background` is 8-bit grey, the video's size. Returns CV_8U, 255 where the robot
// was seen at least once, on `raster`.
Result<cv::Mat> AppearanceComposite(const std::string& video, const cv::Mat& background,
                                    const FloorCalibration& floor,
                                    const RectifyOptions& raster,
                                    const AppearanceOptions& options = {});

// Intersection over union of two binary masks within `region`.
double MaskIoU(const cv::Mat& a, const cv::Mat& b, const cv::Mat& region);

}  // namespace topocover
