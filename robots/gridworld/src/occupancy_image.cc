#include "topocover/gridworld/occupancy_image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace topocover {
namespace {

Result<cv::Mat> ReadGrey(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{"no such image file", path};
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception& e) {
    return Error{std::string("cannot decode image: ") + e.what(), path};
  }
  if (image.empty())
    return Error{"cannot decode image (not a PNG/PGM OpenCV can read)", path};
  if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2GRAY);
  if (image.depth() == CV_16U) image.convertTo(image, CV_8U, 255.0 / 65535.0);
  if (image.type() != CV_8UC1) return Error{"unsupported pixel format", path};
  return image;
}

// Cells across `pixels` of an image (a cell reaching past the edge counts; + 0.0: no
// "-0"). As a double: CheckSizes bounds it before Resample converts it.
double CellsAcross(int pixels, double resolution_m, double cell_size_m) {
  return std::ceil(pixels * resolution_m / cell_size_m - 1e-9) + 0.0;
}

// `blocked` is CV_8U, non-zero where a pixel is not free, row 0 at the top (north).
WorldMap Resample(const cv::Mat& blocked, double resolution_m, double cell_size_m) {
  const int w_cells =
      static_cast<int>(CellsAcross(blocked.cols, resolution_m, cell_size_m));
  const int h_cells =
      static_cast<int>(CellsAcross(blocked.rows, resolution_m, cell_size_m));
  cv::Mat ones;
  cv::threshold(blocked, ones, 0, 1, cv::THRESH_BINARY);
  cv::Mat integral;
  cv::integral(ones, integral, CV_32S);
  WorldMap map;
  map.obstacle = Grid<std::uint8_t>(w_cells, h_cells, 0);
  const double px_per_cell = cell_size_m / resolution_m;
  auto pixel_range = [&](int c, int limit, int* lo, int* hi) {
    // Pixels overlapping [c, c+1) cells, with a small tolerance so that an exact
    // multiple does not pull in the neighbouring pixel.
    // Clamped before the conversion: a cell may span more pixels than an int holds.
    *lo = static_cast<int>(
        std::clamp(std::floor(c * px_per_cell + 1e-9), 0.0, 1.0 * limit));
    *hi = static_cast<int>(
        std::clamp(std::ceil((c + 1) * px_per_cell - 1e-9), 0.0, 1.0 * limit));
  };
  for (int j = 0; j < h_cells; ++j) {
    int r_lo, r_hi;  // image rows, counted from the bottom
    pixel_range(j, blocked.rows, &r_lo, &r_hi);
    // Image rows from the top: [rows - r_hi, rows - r_lo).
    const int top = blocked.rows - r_hi, bottom = blocked.rows - r_lo;
    for (int i = 0; i < w_cells; ++i) {
      int c_lo, c_hi;
      pixel_range(i, blocked.cols, &c_lo, &c_hi);
      const bool partial = c_hi - c_lo < 1 || bottom - top < 1;
      const int sum = integral.at<int>(bottom, c_hi) - integral.at<int>(top, c_hi) -
                      integral.at<int>(bottom, c_lo) + integral.at<int>(top, c_lo);
      // A cell reaching past the image's edge is outside the plan: an obstacle.
      const bool past_edge = (i + 1) * px_per_cell > blocked.cols + 1e-9 ||
                             (j + 1) * px_per_cell > blocked.rows + 1e-9;
      map.obstacle(i, j) = (partial || past_edge || sum > 0) ? 1 : 0;
    }
  }
  return map;
}

Status CheckSizes(const std::string& path, double resolution_m, double cell_size_m,
                  int cols, int rows) {
  const double w = CellsAcross(cols, resolution_m, cell_size_m);
  const double h = CellsAcross(rows, resolution_m, cell_size_m);
  char size[64];
  std::snprintf(size, sizeof size, "%.6g x %.6g", w, h);
  if (!(w <= kMaxGridSideCells && h <= kMaxGridSideCells)) {
    return Error{std::string("the plan would be ") + size + " cells; at most " +
                     std::to_string(kMaxGridSideCells) +
                     " per side (use a larger cell size)",
                 path};
  }
  if (!(w >= 1 && h >= 1)) {
    return Error{std::string("the plan would be ") + size +
                     " cells: the image is a small part of one cell (check the "
                     "resolution and the cell size)",
                 path};
  }
  return OkStatus();
}

}  // namespace

bool OccupancyImageOptions::IsValid(std::string* error) const {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    if (error) *error = "the resolution must be a positive number of metres per pixel";
    return false;
  }
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m)) {
    if (error) *error = "the cell size must be a positive number of metres";
    return false;
  }
  if (free_threshold < 0 || free_threshold > 255) {
    if (error) *error = "the free threshold must be in 0..255";
    return false;
  }
  return true;
}

Result<WorldMap> LoadOccupancyImage(const std::string& path,
                                    const OccupancyImageOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Error{why, path};
  Result<cv::Mat> grey = ReadGrey(path);
  if (!grey) return grey.error();
  if (Status s = CheckSizes(path, options.resolution_m, options.cell_size_m, grey->cols,
                            grey->rows);
      !s) {
    return s.error();
  }
  cv::Mat blocked = *grey < options.free_threshold;
  WorldMap map = Resample(blocked, options.resolution_m, options.cell_size_m);
  map.source = path;
  return map;
}

Result<WorldMap> LoadRosMapYaml(const std::string& path, double cell_size_m) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return Error{"cannot open map YAML file", path};
  } catch (const YAML::Exception& e) {
    return Error{"not valid YAML: " + e.msg, path, e.mark.line + 1, e.mark.column + 1};
  }
  auto require = [&](const char* key) -> std::optional<Error> {
    if (!root.IsMap() || !root[key]) {
      return Error{std::string("missing key '") + key +
                       "' (a ROS map_server YAML needs image, "
                       "resolution, occupied_thresh and free_thresh)",
                   path};
    }
    return std::nullopt;
  };
  for (const char* key : {"image", "resolution", "occupied_thresh", "free_thresh"}) {
    if (auto e = require(key)) return *e;
  }
  std::string image_name;
  double resolution = 0, occupied = 0, free_thresh = 0;
  bool negate = false;
  try {
    image_name = root["image"].as<std::string>();
    resolution = root["resolution"].as<double>();
    occupied = root["occupied_thresh"].as<double>();
    free_thresh = root["free_thresh"].as<double>();
    if (root["negate"]) negate = root["negate"].as<int>() != 0;
  } catch (const YAML::Exception& e) {
    return Error{"bad value: " + e.msg, path, e.mark.line + 1, e.mark.column + 1};
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    return Error{"resolution must be a positive number of metres per pixel", path};
  }
  if (!(free_thresh >= 0.0 && free_thresh <= occupied && occupied <= 1.0)) {
    return Error{"need 0 <= free_thresh <= occupied_thresh <= 1", path};
  }
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
    return Error{"the cell size must be a positive number of metres", path};
  std::filesystem::path image_path(image_name);
  if (image_path.is_relative())
    image_path = std::filesystem::path(path).parent_path() / image_path;
  Result<cv::Mat> grey = ReadGrey(image_path.string());
  if (!grey) return grey.error();
  if (Status s = CheckSizes(path, resolution, cell_size_m, grey->cols, grey->rows); !s) {
    return s.error();
  }
  // map_server: p = (255 - v) / 255, or v / 255 when negated; free when p < free_thresh.
  cv::Mat p;
  grey->convertTo(p, CV_64F, negate ? 1.0 / 255.0 : -1.0 / 255.0, negate ? 0.0 : 1.0);
  cv::Mat blocked = p >= free_thresh;
  WorldMap map = Resample(blocked, resolution, cell_size_m);
  map.source = path;
  return map;
}

}  // namespace topocover
