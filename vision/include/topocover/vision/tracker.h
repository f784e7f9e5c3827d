// Tracking the robot through an overhead video: a background model, the
// foreground (the absolute difference to it, so static round objects on the floor
// vanish), the circle Hough detector in a window around the position a
// constant-velocity model predicts (the whole frame at the start and after a loss),
// and, with a floor calibration, the position on the floor in millimetres.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/core/error.h"
#include "topocover/vision/circle_hough.h"

#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct TrackerOptions {
  // The robot's diameter on the floor (Khepera: 55 mm).
  double robot_diameter_mm = 55.0;
  // Its radius in pixels; 0 = from the floor calibration where the robot is (then
  // the calibration is required).
  double radius_px = 0.0;
  // The search window's half side, in robot radii, around the prediction.
  double window_radii = 3.0;
  // Edge threshold (grey levels per pixel) and minimum confidence of the detector.
  double edge_threshold = 8.0;
  double min_confidence = 0.85;
  // A detection farther than this many radii from the prediction is a jump: lost.
  double max_jump_radii = 2.5;

  bool IsValid(std::string* error) const;
};

struct TrackPoint {
  long long frame = 0;
  double t_s = 0.0;
  double u_px = 0.0, v_px = 0.0;  // NaN when lost
  double confidence = 0.0;
  bool lost = true;
  std::optional<Point2d> floor_mm;
};

class Tracker {
 public:
  // `background`: 8-bit grey, the frames' size. `floor` may be null (pixels only).
  Tracker(const TrackerOptions& options, cv::Mat background,
          const FloorCalibration* floor);

  TrackPoint Process(const cv::Mat& frame, long long index, double t_s);

 private:
  double RadiusAt(const std::optional<Point2d>& pixel) const;

  TrackerOptions options_;
  cv::Mat background_;
  std::optional<FloorCalibration> floor_;
  std::vector<TrackPoint> recent_;  // the last two tracked points
  cv::Mat grey_, diff_;
};

// Whether a detection in the foreground image is a disc that differs from the
// background inside and not outside (used to reject round-looking edge patterns).
bool IsForegroundDisc(const cv::Mat& foreground, const CircleDetection& detection);

// The median of sampled frames (8-bit grey), per pixel.
cv::Mat MedianBackground(const std::vector<cv::Mat>& frames);

// The radius in pixels of a disc of `diameter_mm` on the floor at `floor_mm`.
double ImageRadius(const FloorCalibration& floor, const Point2d& floor_mm,
                   double diameter_mm);

}  // namespace topocover
