#include "topocover/vision/image_file.h"

#include "topocover/core/text_file.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <vector>

namespace topocover {

Status WriteImageFile(const std::string& path, const cv::Mat& image) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::vector<uchar> bytes;
  try {
    if (image.empty() || ext.empty() || !cv::imencode(ext, image, bytes))
      return Error{"cannot encode the image as " + (ext.empty() ? "?" : ext), path};
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot encode the image: ") + e.what(), path};
  }
  return WriteTextFile(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace topocover
