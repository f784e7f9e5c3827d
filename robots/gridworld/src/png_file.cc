#include "png_file.h"

#include <opencv2/imgcodecs.hpp>

namespace topocover {

Status WriteImageFile(const std::string& path, const cv::Mat& image) {
  try {
    if (!cv::imwrite(path, image)) return Error{"cannot write image", path};
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot write image: ") + e.what(), path};
  }
  return OkStatus();
}

}  // namespace topocover
