// Reading an OpenCV YAML matrix (!!opencv-matrix) as doubles, its shape checked before
// OpenCV allocates it: a file that says `rows: 4000000000` is an error, not an attempt
// to allocate gigabytes.
#pragma once

#include "topocover/core/error.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <string>

namespace topocover::calibration_yaml {

// The matrix at `key` with `min_count` to `max_count` values (stored as any numeric
// type), as CV_64F, every value finite; `what` says what was expected.
inline Result<cv::Mat> ReadDoubles(const cv::FileStorage& fs, const char* key,
                                   std::size_t min_count, std::size_t max_count,
                                   const std::string& what, const std::string& path) {
  const std::string name(key);
  const cv::FileNode node = fs[key];
  auto bad = [&](const std::string& why) {
    return Error{"key " + name + ": " + why + " (expected " + what + ")", path};
  };
  if (!node.isMap() || !node["rows"].isInt() || !node["cols"].isInt() ||
      !node["data"].isSeq()) {
    return bad("not a matrix (rows, cols and data)");
  }
  const int rows = static_cast<int>(node["rows"]), cols = static_cast<int>(node["cols"]);
  if (rows < 1 || cols < 1 || rows > 1000 || cols > 1000)
    return bad("a matrix of that shape");
  const std::size_t count = static_cast<std::size_t>(rows) * cols;
  if (count < min_count || count > max_count || node["data"].size() != count)
    return bad(std::to_string(rows) + " x " + std::to_string(cols) + " values");
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    return bad("not a matrix as stored");
  }
  if (m.empty() || m.total() != count || m.channels() != 1)
    return bad("a matrix of that shape");
  m.convertTo(m, CV_64F);
  for (auto it = m.begin<double>(); it != m.end<double>(); ++it) {
    if (!std::isfinite(*it)) return bad("a value is not finite");
  }
  return m;
}

}  // namespace topocover::calibration_yaml
