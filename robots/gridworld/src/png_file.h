// Writing an image file, OpenCV's exceptions turned into an Error naming the path.
#pragma once

#include "topocover/core/error.h"

#include <opencv2/core.hpp>

#include <string>

namespace topocover {

Status WriteImageFile(const std::string& path, const cv::Mat& image);

}  // namespace topocover
