// The floor plane: which pixel sees which floor point, in millimetres, both ways.
// Fitted with Ceres from correspondences between floor points and image pixels, by
// one of two models:
//  - kPose: the camera's pose above the floor, with known intrinsics (a chessboard
//    calibration);
//  - kPlanar: with no chessboard calibration at hand, the camera fitted from the
//    floor points alone, as Tsai's coplanar method does: one focal length (fx = fy),
//    the principal point fixed at the image centre or free, one or two radial terms,
//    and the pose.
// Floor frame: x, y on the floor in mm, z up out of the floor; the camera frame is
// OpenCV's (x right, y down, z forward).
#pragma once

#include "topocover/calibration/camera_model.h"
#include "topocover/core/error.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct FloorCorrespondence {
  Point2d floor_mm;
  Point2d pixel;
};

// CSV read by column name (a header naming x_mm, y_mm, u_px, v_px in any order;
// other columns ignored) or SwisTrack's XML point lists
// (<point><xworld/><yworld/><ximage/><yimage/></point>). Errors name the file and the
// line or point.
Result<std::vector<FloorCorrespondence>> LoadFloorPoints(const std::string& path);

enum class FloorModel { kPose, kPlanar };

struct FloorOptions {
  FloorModel model = FloorModel::kPlanar;
  // kPlanar: how many radial terms (1: k1, as Tsai; 2: k1, k2).
  int radial_terms = 2;
  // kPlanar: keep the principal point at the image centre.
  bool fix_principal_point = false;
  int image_width = 640, image_height = 480;  // kPlanar: the image size
  // A fit whose reprojection RMS exceeds this is refused, the worst point named: a
  // point far off, or points of another camera (a real floor calibration has a few
  // pixels at most).
  double max_rms_px = 25.0;
  bool IsValid(std::string* error) const;
};

struct FloorCalibration {
  FloorModel model = FloorModel::kPlanar;
  CameraIntrinsics camera;
  // camera_from_floor: X_camera = R(rotation) X_floor + translation, in mm;
  // rotation as an angle-axis vector (OpenCV's rvec).
  std::array<double, 3> rotation{0, 0, 0};
  std::array<double, 3> translation{0, 0, 1000};
  // The covariance of the fitted parameters (row-major, parameters in the order of
  // `parameter_names`), scaled by the residual variance.
  std::vector<std::string> parameter_names;
  std::vector<double> covariance;
};

struct FloorSummary {
  FloorCalibration calibration;
  double rms_px = 0.0;         // reprojection, OpenCV's definition
  double mean_error_mm = 0.0;  // |ImageToFloor(pixel) - floor point|, over the points
  double max_error_mm = 0.0;
  double loo_mean_error_mm = 0.0;  // the same, each point left out of its own fit
  std::vector<double> error_mm;    // per point

  // model, points, rms_px, the floor errors, the intrinsics, rotation_vector and
  // translation_vector_mm.
  nlohmann::json ToJson() const;
  std::string BriefReport() const;
};

// The points over an image of the view: each measured pixel circled in green, its
// reprojection crossed in red, a yellow line between them.
cv::Mat DrawFloorCheck(const cv::Mat& image,
                       const std::vector<FloorCorrespondence>& points,
                       const FloorCalibration& calibration);

// The model's free parameters (11 for kPlanar with both radial terms and a free
// principal point, 6 for kPose).
int FloorFreeParameters(const FloorOptions& options);

// Needs points not all on one line, at least two equations (a point gives two) more
// than the model has free parameters (FloorFreeParameters: 7 points for the full
// planar model, 4 for kPose): fewer would fit exactly, with nothing to tell a right
// calibration from a wrong one. `camera` is used (and kept fixed) by FloorModel::kPose.
// The leave-one-out fits start from the full fit and run on every core; `progress`,
// when set, is called with (fits done, fits in all) as they finish.
Result<FloorSummary> CalibrateFloor(
    const std::vector<FloorCorrespondence>& points, const FloorOptions& options,
    const CameraIntrinsics* camera = nullptr, bool leave_one_out = true,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

// Heights are measured from the floor towards the camera, whichever way the floor
// frame's z points: a floor frame whose x and y look, from the camera, as the
// image's x and y do (x right, y down) has z pointing away from the camera. This
// is +1 when the camera lies on the floor frame's +z side, -1 when on its -z side.
double CameraSide(const FloorCalibration& floor);
// The camera centre's distance from the floor plane, mm.
double CameraHeightMm(const FloorCalibration& floor);

// The pixel of the point `height_mm` above the floor point (towards the camera: a
// robot's top is seen there, not where its centre stands).
Point2d FloorToImage(const FloorCalibration& floor, const Point2d& floor_mm,
                     double height_mm = 0.0);
// The floor position under the point `height_mm` above the floor that a pixel sees
// (undistorting): where the ray meets the plane at that height. nullopt if it
// misses it.
std::optional<Point2d> ImageToFloor(const FloorCalibration& floor, const Point2d& pixel,
                                    double height_mm = 0.0);
// The 2 x 2 covariance (mm^2, row-major) of ImageToFloor(pixel) propagated from the
// parameters' covariance.
std::array<double, 4> FloorPointCovariance(const FloorCalibration& floor,
                                           const Point2d& pixel);

// The derivatives of ImageToFloor(pixel, height) with respect to the fitted
// parameters (in the order of `parameter_names`): 2 m values, d x / d p then
// d y / d p, by central differences. Empty without a covariance, or where the pixel
// misses the floor.
std::vector<double> FloorJacobian(const FloorCalibration& floor, const Point2d& pixel,
                                  double height_mm = 0.0);
// Offsets of the fitted parameters drawn from their covariance (m values; empty
// without one). With FloorJacobian, a linearised draw of where a pixel lands: the
// floor positions vary as the data allow even where the parameters trade off along
// a curved valley (a camera's focal length against its height), where a calibration
// drawn whole can leave the valley and stop being the camera.
std::vector<double> SampleParameterOffsets(const FloorCalibration& floor,
                                           std::uint64_t seed);

// A calibration drawn from the fitted parameters' covariance (a multivariate normal
// around them, drawn again where a draw is not a camera: its lens folding over within
// the image, or the camera not above the floor): for propagating calibration
// uncertainty by resampling. Returns the calibration itself when it has no
// covariance (or after 100 draws that are not cameras).
FloorCalibration SampleFloorCalibration(const FloorCalibration& floor,
                                        std::uint64_t seed);

Status WriteFloorYaml(const std::string& path, const FloorSummary& summary);
Result<FloorCalibration> ReadFloorYaml(const std::string& path);
// floor.yml with, when `camera_yaml` is not empty, the intrinsics of a chessboard
// calibration (OpenCV YAML) in place of the floor file's. Errors name the file.
Result<FloorCalibration> ReadFloorWithCamera(const std::string& floor_yaml,
                                             const std::string& camera_yaml);

}  // namespace topocover
