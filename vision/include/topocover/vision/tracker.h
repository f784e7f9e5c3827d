// Tracking the robot through an overhead video: a background model brought to each
// frame's light (a gain, the median ratio of frame to model where the tracker
// looks), the circle Hough detector on the frame's edges that the model does not
// explain (so printed markings, discs lying on the floor and the floor's edges the
// robot hides do not vote), in a window around the position a constant-velocity
// model predicts (the whole frame at the start and after a loss), a check that the
// circle differs from the model inside and not around it, and, with a floor
// calibration, the position on the floor in millimetres.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/core/error.h"
#include "topocover/vision/circle_hough.h"
#include "topocover/vision/video_reader.h"

#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct TrackerOptions {
  // The robot's diameter on the floor (Khepera: 55 mm).
  double robot_diameter_mm = 55.0;
  // The height of what the camera sees as the robot's circle (its top) above the
  // floor, mm: pixels are projected onto the plane z = height, so the positions are
  // the floor points under the top's centre (a Khepera is about 30 mm tall; 0: a flat
  // robot, or a mark on the floor).
  double robot_height_mm = 0.0;
  // Its radius in pixels; 0 = from the floor calibration where the robot is (then
  // the calibration is required).
  double radius_px = 0.0;
  // The search window's half side, in robot radii, around the prediction: at most
  // `window_radii`; once the motion model has velocity, `min_window_radii` plus
  // four times the last prediction error (gating: a well-predicted robot is
  // searched for where it can be, not everywhere).
  double window_radii = 3.0;
  double min_window_radii = 1.5;
  // Edge threshold (grey levels per pixel) and minimum confidence of the detector
  // (the fraction of the outline seen) to find the robot.
  double edge_threshold = 8.0;
  double min_confidence = 0.85;
  // Once tracked, a detection within `near_radii` radii of the prediction needs only
  // this confidence: a robot partly hidden, or over a floor of its own grey, shows
  // part of its outline.
  double min_tracking_confidence = 0.25;
  double near_radii = 0.5;
  // For this long after a loss, the robot is first searched for within
  // `window_radii` of where it was last seen (it was hidden, or showed too little of
  // itself), with `min_coasting_confidence` (without a prediction, more of the
  // outline is needed than while tracked), then in the whole frame for a whole one.
  double coast_s = 2.0;
  double min_coasting_confidence = 0.35;
  // A detection farther than this many radii from the prediction is a jump: lost.
  double max_jump_radii = 2.5;
  // A mark on the robot's top, off its centre towards its heading, from which the
  // heading is read: +1 a mark brighter than the body, -1 darker, 0 no mark (the
  // heading then comes from the motion, in the TUM output only). Its centre lies
  // `mark_offset` robot radii from the robot's centre; a frame whose ring through
  // the mark shows less than `mark_min_contrast` grey levels gets no heading.
  int mark_polarity = 0;
  double mark_offset = 0.45;
  double mark_min_contrast = 12.0;
  // The mark's height above the floor, mm, where it is not on the top (a disc on a
  // stalk; with a floor calibration): its ring is looked for round the robot's axis
  // at that height, and its direction carried onto the floor from there. < 0: on the
  // top.
  double mark_height_mm = -1.0;

  bool IsValid(std::string* error) const;
};

struct TrackPoint {
  long long frame = 0;
  double t_s = 0.0;
  double u_px = 0.0, v_px = 0.0;  // NaN when lost
  double confidence = 0.0;
  // The centre's standard error from the circle's fit, pixels (0 when lost, or for
  // the OpenCV baseline).
  double sigma_px = 0.0;
  bool lost = true;
  std::optional<Point2d> floor_mm;
  // From the mark: on the floor (radians, counter-clockwise from +x) with a floor
  // calibration, else in the image (atan2(dv, du), v pointing down).
  std::optional<double> heading_rad;
};

// The direction of the mark seen from `centre` on the ring of `ring_px` in an 8-bit
// grey image (image angle, atan2(dv, du)), or nullopt when the ring's contrast is
// below `min_contrast`. `polarity`: +1 the mark is the brightest part, -1 the darkest.
std::optional<double> MarkDirection(const cv::Mat& grey, const Point2d& centre,
                                    double ring_px, int polarity, double min_contrast);

class Tracker {
 public:
  // `background`: 8-bit grey, the frames' size. `floor` may be null (pixels only).
  Tracker(const TrackerOptions& options, cv::Mat background,
          const FloorCalibration* floor);

  // One frame: BGR, or grey in `range` (limited-range luma is stretched, only
  // where the tracker looks).
  TrackPoint Process(const cv::Mat& frame, long long index, double t_s,
                     LumaRange range = LumaRange::kFull);

 private:
  double RadiusAt(const std::optional<Point2d>& pixel);
  // Where a tall robot's base lies in the image from its top seen at pixel `top`,
  // and its radius there, into the detector's options; none for a flat robot,
  // without a calibration, or where the parallax is under 0.05 px.
  void SetBase(const Point2d& top, CircleHoughOptions* h) const;
  // The heading from the mark on the robot detected as `d` (frame pixels), the
  // region searched `roi`, into `p` (its floor position set).
  void ReadHeading(const CircleDetection& d, const cv::Rect& roi, TrackPoint* p) const;
  // The detection in a window of half side `half_px` around `centre` (the whole
  // frame without one) that passes the foreground check, in frame pixels; the
  // region searched is left in roi_ and its grey, reference and difference images.
  std::optional<CircleDetection> Search(const cv::Mat& frame, LumaRange range,
                                        const CircleHoughOptions& h,
                                        const std::optional<Point2d>& centre,
                                        double half_px);

  static constexpr int kRadiusBlock = 16;

  TrackerOptions options_;
  cv::Mat background_;
  std::optional<FloorCalibration> floor_;
  std::vector<TrackPoint> recent_;  // the last two tracked points
  std::optional<TrackPoint> last_seen_;
  cv::Rect roi_;
  double last_error_px_ = 0.0;  // |detection - prediction| at the last one
  double radius_ratio_ = 0.0;   // whole outlines' radius / the calibration's; 0: none yet
  cv::Mat grey_, reference_, diff_;
  std::vector<float> ratios_;
  std::vector<double> radius_cache_;  // per block; < 0 = not computed yet
};

// Whether a detection in the foreground image is a disc that differs from the
// background inside and not around it (used to reject round-looking edge patterns):
// its inside differs by 8 grey levels or more on average, and at least half of the
// ring around it (1.3 to 1.7 radii) by less than half of that.
bool IsForegroundDisc(const cv::Mat& foreground, const CircleDetection& detection);

// The light of `frame` relative to `background` (both 8-bit grey, the same size):
// the median ratio over every `step`-th pixel in each direction where the background
// is 16 or brighter (1 when there is none). `scratch` is a buffer kept by the caller.
double RelativeGain(const cv::Mat& frame, const cv::Mat& background, int step,
                    std::vector<float>* scratch);

// The OpenCV baseline on one frame (BGR, or grey in `range`): cv::HoughCircles
// (gradient method) on the whole frame after a 7 x 7 Gaussian blur, for radii
// within 20% of `radius_px`; the strongest circle's centre, or nullopt.
std::optional<Point2d> HoughCirclesBaseline(const cv::Mat& frame, double radius_px,
                                            LumaRange range = LumaRange::kFull);

// The median of sampled frames (8-bit grey), per pixel.
cv::Mat MedianBackground(const std::vector<cv::Mat>& frames);

// The radius in pixels of a disc of `diameter_mm` at `height_mm` above the floor
// point `floor_mm`.
double ImageRadius(const FloorCalibration& floor, const Point2d& floor_mm,
                   double diameter_mm, double height_mm = 0.0);

}  // namespace topocover
