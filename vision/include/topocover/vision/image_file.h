// Images written whole: encoded in memory (the format from the file's extension, as
// cv::imwrite does) and written through WriteTextFile, so that a process killed while
// writing leaves the previous image or the new one, never a torn file.
#pragma once

#include "topocover/core/error.h"

#include <opencv2/core.hpp>

#include <string>

namespace topocover {

// An error names the file when the image cannot be encoded (an extension OpenCV does
// not know, an empty image) or written.
Status WriteImageFile(const std::string& path, const cv::Mat& image);

}  // namespace topocover
