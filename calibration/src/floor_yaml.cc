// floor.yml: the floor calibration written and read as OpenCV YAML (its matrices'
// shapes and values checked as they are read), and read with another camera file's
// intrinsics.
#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/floor.h"
#include "topocover/core/text_file.h"

#include "yaml_matrix.h"
#include <opencv2/core.hpp>

#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace topocover {

Status WriteFloorYaml(const std::string& path, const FloorSummary& s) {
  const FloorCalibration& f = s.calibration;
  try {
    // Built in memory and written whole (a temporary file renamed over it).
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) return Error{"cannot write", path};
    fs << "model" << (f.model == FloorModel::kPlanar ? "planar" : "pose");
    fs << "image_width" << f.camera.width << "image_height" << f.camera.height;
    fs << "camera_matrix"
       << (cv::Mat_<double>(3, 3) << f.camera.fx, 0, f.camera.cx, 0, f.camera.fy,
           f.camera.cy, 0, 0, 1);
    fs << "distortion_coefficients"
       << cv::Mat(
              std::vector<double>(f.camera.distortion.begin(), f.camera.distortion.end()),
              true);
    fs << "rotation_vector"
       << cv::Mat(std::vector<double>(f.rotation.begin(), f.rotation.end()), true);
    fs << "translation_vector_mm"
       << cv::Mat(std::vector<double>(f.translation.begin(), f.translation.end()), true);
    fs << "rms_px" << s.rms_px << "mean_error_mm" << s.mean_error_mm << "max_error_mm"
       << s.max_error_mm << "loo_mean_error_mm" << s.loo_mean_error_mm;
    fs << "parameter_names" << f.parameter_names;
    if (!f.covariance.empty()) {
      const int m = static_cast<int>(f.parameter_names.size());
      fs << "parameter_covariance"
         << cv::Mat(m, m, CV_64F, const_cast<double*>(f.covariance.data()));
    }
    return WriteTextFile(path, fs.releaseAndGetString());
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot write: ") + e.what(), path};
  }
}

Result<FloorCalibration> ReadFloorYaml(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{"no such floor file", path};
  FloorCalibration f;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return Error{"cannot read as OpenCV YAML", path};
    for (const char* key :
         {"model", "camera_matrix", "distortion_coefficients", "rotation_vector",
          "translation_vector_mm", "image_width", "image_height"}) {
      if (fs[key].empty()) return Error{std::string("missing key ") + key, path};
    }
    const std::string model =
        fs["model"].isString() ? static_cast<std::string>(fs["model"]) : "";
    if (model != "planar" && model != "pose")
      return Error{"key model: expected planar or pose", path};
    f.model = model == "pose" ? FloorModel::kPose : FloorModel::kPlanar;
    Result<cv::Mat> k =
        calibration_yaml::ReadDoubles(fs, "camera_matrix", 9, 9, "a 3 x 3 matrix", path);
    if (!k) return k.error();
    Result<cv::Mat> d = calibration_yaml::ReadDoubles(fs, "distortion_coefficients", 5, 5,
                                                      "5 coefficients", path);
    if (!d) return d.error();
    Result<cv::Mat> r =
        calibration_yaml::ReadDoubles(fs, "rotation_vector", 3, 3, "a 3-vector", path);
    if (!r) return r.error();
    Result<cv::Mat> t = calibration_yaml::ReadDoubles(fs, "translation_vector_mm", 3, 3,
                                                      "a 3-vector", path);
    if (!t) return t.error();
    if (k->rows != 3) return Error{"key camera_matrix: expected a 3 x 3 matrix", path};
    f.camera.fx = k->at<double>(0, 0);
    f.camera.fy = k->at<double>(1, 1);
    f.camera.cx = k->at<double>(0, 2);
    f.camera.cy = k->at<double>(1, 2);
    for (int i = 0; i < 5; ++i) f.camera.distortion[i] = d->at<double>(i);
    for (int i = 0; i < 3; ++i) {
      f.rotation[i] = r->at<double>(i);
      f.translation[i] = t->at<double>(i);
    }
    if (cv::norm(*r) > 100)
      return Error{"key rotation_vector: an angle of at most 100 rad expected", path};
    if (cv::norm(*t) > 1e9)
      return Error{"key translation_vector_mm: at most 1e9 mm expected", path};
    for (const char* key : {"image_width", "image_height"}) {
      if (!fs[key].isInt())
        return Error{std::string("key ") + key + ": expected a whole number", path};
    }
    f.camera.width = static_cast<int>(fs["image_width"]);
    f.camera.height = static_cast<int>(fs["image_height"]);
    if (Status s = CheckIntrinsics(f.camera, path); !s) return s.error();
    fs["parameter_names"] >> f.parameter_names;
    if (!fs["parameter_covariance"].empty()) {
      const std::size_t n = f.parameter_names.size();
      Result<cv::Mat> c = calibration_yaml::ReadDoubles(
          fs, "parameter_covariance", n * n, n * n,
          "a square matrix, a row per parameter_names entry", path);
      if (!c) return c.error();
      f.covariance.assign(c->begin<double>(), c->end<double>());
    }
  } catch (const std::exception& e) {
    // cv::Exception, and what OpenCV's YAML parser lets through from the standard
    // library on some malformed files (std::length_error).
    return Error{std::string("malformed floor file: ") + e.what(), path};
  }
  return f;
}

Result<FloorCalibration> ReadFloorWithCamera(const std::string& floor_yaml,
                                             const std::string& camera_yaml) {
  Result<FloorCalibration> floor = ReadFloorYaml(floor_yaml);
  if (!floor || camera_yaml.empty()) return floor;
  Result<CameraIntrinsics> camera = ReadCameraYaml(camera_yaml);
  if (!camera) return camera.error();
  floor->camera = *camera;
  return floor;
}

}  // namespace topocover
