// Writing an image file, OpenCV's exceptions turned into an Error naming the path.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "topocover/core/error.h"

namespace topocover {

Status WriteImageFile(const std::string& path, const cv::Mat& image);

}  // namespace topocover
