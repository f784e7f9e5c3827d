// The appearance composite (our reading of the thesis's section 7.4): the robot
// segmented in every frame against the background model, warped onto the metric
// floor raster and united over the video. Streaming. Gated by the track
// (AddTracked), it counts the robot and nothing else: of each frame's foreground only
// the part of the region at the tracked robot that lies within the robot's top as
// the camera sees it (a disc of its image radius), its convex hull; a shadow, an arm
// or an occluder beside or touching it is not counted, nor anything in frames where
// it was lost.
// The foreground is the robot's where it differs from the background in colour, or in
// grey beyond what a shadow does: the background is first brought to the frame's
// light (the median ratio of frame to background around the robot: a drift, a
// flicker); beyond the top's image radius (in the margin the blur asks for), a pixel
// darker than that, down to shadow_min_ratio of it, whose chroma is the background's
// scaled to its light (a shadow darkens, it does not colour) is floor in shadow. A robot
// over a floor feature of its own brightness but another colour stays whole; a grey robot
// over a grey feature of its own grey is seen only where it differs (the hull fills the
// holes, not the notches at its rim).
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/calibration/rectify.h"
#include "topocover/core/error.h"
#include "topocover/vision/track_video.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace topocover {

struct AppearanceOptions {
  int threshold = 25;  // grey levels of difference to the background at the frame's light
  // Colour: a difference of chroma (|dCb| + |dCr|, full-range levels, against the
  // background's chroma scaled to the pixel's light) above this is the robot's,
  // whatever the grey. 0: grey alone.
  int chroma_threshold = 16;
  // Beyond the top's image radius (within shape_margin_px), a pixel darker than the
  // background's light but at least this fraction of it, with the background's chroma
  // (within chroma_threshold), is floor in shadow. 1: no pixel is taken for a shadow.
  double shadow_min_ratio = 0.55;
  int open_px = 2;  // radius of the opening that removes noise
  // AddTracked: the robot's top is taken as a disc this much wider than its image
  // radius (the rim's anti-aliasing and blur), pixels.
  double shape_margin_px = 0.0;
  bool IsValid(std::string* error) const;
};

// The union being built frame by frame: each frame's foreground (its difference to
// the background, thresholded and opened) is united in the image, and the union is
// warped onto the floor once (nearest neighbour: the same as uniting warped masks).
class AppearanceAccumulator {
 public:
  explicit AppearanceAccumulator(const AppearanceOptions& options = {});
  // Gated by the track: only the foreground region that holds the tracked centre
  // (`centre_px`, the image radius of the robot's top `radius_px`), within that disc
  // (widened by shape_margin_px), its convex hull (the top is convex: a floor
  // feature of the robot's grey under it leaves no hole). The frame's chroma is used
  // where it has one (TrackFrame). Frames where the robot was lost are not to be
  // added.
  Status AddTracked(const TrackFrame& frame, const Point2d& centre_px, double radius_px);
  // The union so far, in the image (CV_8U, 255 where the robot was seen; empty before
  // the first frame).
  const cv::Mat& united() const { return united_; }
  // CV_8U on `raster`, 255 where the robot was seen at least once: what was seen is
  // placed on the floor from the plane `height_mm` above it (the robot's top, where
  // AddTracked gated it).
  Result<cv::Mat> Composite(const FloorCalibration& floor, const RectifyOptions& raster,
                            double height_mm = 0.0) const;

 private:
  Status Check(const TrackFrame& frame);
  // The foreground of `window` (255: the robot's, by grey or colour; not a shadow
  // beyond the top's image radius `radius_px` about `centre_px`).
  void Foreground(const TrackFrame& frame, const cv::Rect& window,
                  const Point2d& centre_px, double radius_px);
  AppearanceOptions options_;
  cv::Mat kernel_, united_, mask_, fill_, disc_;
  std::vector<cv::Point> points_, hull_;
  std::vector<float> ratios_;
  std::vector<int> chroma_column_;
};

// Intersection over union of two binary masks within `region`.
double MaskIoU(const cv::Mat& a, const cv::Mat& b, const cv::Mat& region);

}  // namespace topocover
