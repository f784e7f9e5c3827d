// Writing a PNG file whole (encoded in memory, a temporary file renamed over it),
// OpenCV's exceptions turned into an Error naming the path.
#pragma once

#include "topocover/core/error.h"

#include <opencv2/core.hpp>

#include <string>

namespace topocover {

Status WritePngFile(const std::string& path, const cv::Mat& image);

}  // namespace topocover
