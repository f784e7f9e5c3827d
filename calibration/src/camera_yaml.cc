#include "topocover/calibration/camera_yaml.h"

#include "topocover/core/text_file.h"

#include "yaml_matrix.h"
#include <opencv2/core.hpp>

#include <filesystem>

namespace topocover {

Result<CameraIntrinsics> ReadCameraYaml(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{"no such camera file", path};
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ))
      return Error{"cannot read as OpenCV YAML", path};
  } catch (const std::exception& e) {
    // cv::Exception, and what OpenCV's YAML parser lets through from the standard
    // library on some malformed files (std::length_error).
    return Error{std::string("not OpenCV YAML: ") + e.what(), path};
  }
  CameraIntrinsics c;
  cv::Mat k, d;
  try {
    for (const char* key : {"camera_matrix", "distortion_coefficients"}) {
      if (fs[key].empty()) {
        return Error{
            std::string("missing or malformed key ") + key +
                (key[0] == 'c' ? " (expected a 3 x 3 matrix)" : " (expected 4 or more)"),
            path};
      }
    }
    Result<cv::Mat> km =
        calibration_yaml::ReadDoubles(fs, "camera_matrix", 9, 9, "a 3 x 3 matrix", path);
    if (!km) return km.error();
    Result<cv::Mat> dm = calibration_yaml::ReadDoubles(fs, "distortion_coefficients", 4,
                                                       14, "4 to 14 coefficients", path);
    if (!dm) return dm.error();
    k = km->reshape(1, 3);
    d = *dm;
    for (const char* key : {"image_width", "image_height"}) {
      if (!fs[key].isInt()) {
        return Error{
            std::string(fs[key].empty() ? "missing key " : "not a whole number: ") + key,
            path};
      }
    }
    c.width = static_cast<int>(fs["image_width"]);
    c.height = static_cast<int>(fs["image_height"]);
  } catch (const std::exception& e) {
    return Error{std::string("malformed camera file: ") + e.what(), path};
  }
  c.fx = k.at<double>(0, 0);
  c.fy = k.at<double>(1, 1);
  c.cx = k.at<double>(0, 2);
  c.cy = k.at<double>(1, 2);
  for (std::size_t i = 0; i < 5 && i < d.total(); ++i)
    c.distortion[i] = d.at<double>(static_cast<int>(i));
  if (Status s = CheckIntrinsics(c, path); !s) return s.error();
  return c;
}

Status WriteCameraYaml(const std::string& path, const CameraIntrinsics& c,
                       const CameraYamlExtras& extras) {
  try {
    // Built in memory and written whole (a temporary file renamed over it).
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) return Error{"cannot write", path};
    fs << "image_width" << c.width << "image_height" << c.height;
    const cv::Mat k = (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
    fs << "camera_matrix" << k;
    fs << "distortion_coefficients"
       << cv::Mat(cv::Mat_<double>(5, 1, const_cast<double*>(c.distortion.data())));
    if (extras.avg_reprojection_error >= 0)
      fs << "avg_reprojection_error" << extras.avg_reprojection_error;
    if (!extras.per_view_reprojection_errors.empty()) {
      fs << "per_view_reprojection_errors"
         << cv::Mat(extras.per_view_reprojection_errors, true);
    }
    if (!extras.sigma.empty()) fs << "parameter_sigma" << cv::Mat(extras.sigma, true);
    return WriteTextFile(path, fs.releaseAndGetString());
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot write: ") + e.what(), path};
  }
}

}  // namespace topocover
