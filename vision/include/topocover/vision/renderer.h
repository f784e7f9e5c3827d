// Synthetic overhead videos with ground truth: a robot following a true trajectory
// (the emulator's truth format: t_s, x_mm, y_mm, theta_rad) rendered through a real
// camera model (distortion included) over a background, with sensor noise, motion
// blur, flicker, a slow drift of the light, a shadow moving with the robot, an
// occluder and a person's arm reaching in; the truth in image pixels beside it.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/core/error.h"
#include "topocover/environment/arena.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace topocover {

struct TruthPose {
  double t_s = 0, x_mm = 0, y_mm = 0, theta_rad = 0;
};

// Reads the truth CSV (a header line allowed); errors name the file and line.
Result<std::vector<TruthPose>> LoadTruthCsv(const std::string& path);
Status WriteTruthCsv(const std::string& path, const std::vector<TruthPose>& truth);

struct RenderOptions {
  double fps = 15.0;
  double robot_diameter_mm = 55.0;
  // The body is a cylinder this tall (mm): its top, at this height, is drawn where
  // the camera sees it, over its visible side (0: a disc on the floor).
  double robot_height_mm = 0.0;
  int robot_grey = 45;  // the top's grey level
  int side_grey = 70;   // the side's
  int mark_grey = 235;  // a light mark on top, towards the heading
  // The mark's height above the floor (towards the camera), mm, where it is not on
  // the top (a disc on a stalk); < 0: on the top.
  double mark_height_mm = -1.0;
  double noise_sigma = 2.0;  // Gaussian sensor noise, grey levels
  double flicker = 0.03;     // relative amplitude of a 5 Hz illumination flicker
  int blur_samples = 3;      // sub-frame renders averaged over the exposure
  double exposure_s = 0.03;
  // An occluder (a grey square over the robot) from occlusion_start_s for
  // occlusion_s seconds; none when occlusion_s is 0.
  double occlusion_start_s = 0.0;
  double occlusion_s = 0.0;
  // The light falls linearly by this fraction of its level from the first frame to
  // the last (0.15: a 15% drift; 0: none).
  double brightness_drift = 0.0;
  // A shadow moving with the robot, cast by a light off to one side: the base's disc
  // moved by shadow_offset_mm on the floor and joined to the base (a cylinder's
  // shadow), its rim blurred over shadow_blur_mm (a Gaussian's sigma), the floor
  // under it darkened by shadow_darkness (0: no shadow; 0.4: to 60%).
  Point2d shadow_offset_mm{0.0, 0.0};
  double shadow_darkness = 0.0;
  double shadow_blur_mm = 6.0;
  // A person's arm reaching in from the image's left edge, from arm_start_s for
  // arm_s seconds (0: none): its tip moves in for the first 35% of the time towards
  // 1.5 robot radii beyond where the robot is halfway through, rests, and goes out
  // in the last 35%; it is arm_width_px wide and arm_grey bright.
  double arm_start_s = 0.0;
  double arm_s = 0.0;
  double arm_width_px = 50.0;
  int arm_grey = 170;
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
};

// Static things on the floor, drawn into the background before rendering (so the
// tracker's background model contains them): discs (a centre and a radius, mm) and
// wall segments (mm, drawn `wall_mm` thick).
struct FloorDisc {
  Point2d centre_mm;
  double radius_mm = 0;
};
struct FloorWall {
  Point2d a_mm, b_mm;
};
void DrawFloorShapes(cv::Mat* background, const FloorCalibration& floor,
                     const std::vector<FloorDisc>& discs,
                     const std::vector<FloorWall>& walls, const cv::Scalar& bgr,
                     double wall_mm = 10.0);
// The same in grey `grey`.
void DrawFloorShapes(cv::Mat* background, const FloorCalibration& floor,
                     const std::vector<FloorDisc>& discs,
                     const std::vector<FloorWall>& walls, int grey,
                     double wall_mm = 10.0);

// An arena's walls and discs (its origin applied) drawn on the background in grey
// `grey`, walls as thick as the arena says (a zero-thickness wall, a surface, 2 mm so
// that it shows).
void DrawArenaShapes(cv::Mat* background, const FloorCalibration& floor,
                     const Arena& arena, int grey = 70);

// `count` discs of the robot's size at seeded random places within `radius_mm` of
// the floor origin: distractors a tracker must not lock onto.
std::vector<FloorDisc> RandomDistractors(int count, double robot_diameter_mm,
                                         double radius_mm, std::uint64_t seed);

// The pixel of the robot's top's centre (its height applied) per frame.
struct TruthPixel {
  long long frame = 0;
  double t_s = 0, u_px = 0, v_px = 0;
  // The fraction of the robot's top in view (not under the occluder or the arm), and
  // whether all of it is.
  double visible_fraction = 1.0;
  bool visible = true;
};

struct RenderSummary {
  long long frames = 0;
  std::vector<TruthPixel> truth_px;
};

// frame,t_s,u_px,v_px,visible,visible_fraction per frame.
Status WriteTruthPixelsCsv(const std::string& path, const std::vector<TruthPixel>& truth);

// Interpolates the truth at t (clamped to its ends).
TruthPose TruthAt(const std::vector<TruthPose>& truth, double t_s);

// Writes the video (MJPG in AVI, or PNG frames when `out` contains '%', e.g.
// frames/%05d.png) and returns the truth in pixels. `background` is 8-bit BGR, the
// camera's size.
Result<RenderSummary> RenderVideo(const std::vector<TruthPose>& truth,
                                  const FloorCalibration& floor,
                                  const cv::Mat& background, const RenderOptions& options,
                                  const std::string& out);

}  // namespace topocover
