#include "png_file.h"

#include "topocover/core/text_file.h"

#include <opencv2/imgcodecs.hpp>

#include <vector>

namespace topocover {

Status WritePngFile(const std::string& path, const cv::Mat& image) {
  // Encoded in memory and written whole (a temporary file renamed over it).
  std::vector<uchar> bytes;
  try {
    if (!cv::imencode(".png", image, bytes)) return Error{"cannot encode image", path};
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot encode image: ") + e.what(), path};
  }
  return WriteTextFile(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace topocover
