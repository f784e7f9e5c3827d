// C and L of a real run (reference section 4, thesis section 5.3.4), on a metric
// raster of the floor: the arena's coverable area, the floor swept by the robot's
// footprint along its path (the path composite), and ||Pm|| from strips of width dx.
// Shares the metric definitions with the simulator (core/coverage_metrics.h).
#pragma once

#include "topocover/calibration/rectify.h"
#include "topocover/core/coverage_metrics.h"
#include "topocover/core/error.h"
#include "topocover/gridworld/environment.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct ArenaRaster {
  RectifyOptions raster;  // mm per pixel and the floor rectangle
  cv::Mat free;           // CV_8U, 255 inside the arena and off its obstacles
  cv::Mat coverable;      // CV_8U, 255 where the robot's disc can sweep
};

// The arena (an environment in mm; `origin X Y` places it on the floor) rasterised
// at `mm_per_px`; lines are walls `wall_mm` thick. Coverable: the free area opened
// by the robot's radius (eroded, then dilated): the floor the disc can reach.
Result<ArenaRaster> RasteriseArena(const Environment& arena, double mm_per_px,
                                   double robot_diameter_mm, double wall_mm = 10.0);

// Keeps of the coverable area only what the disc can reach from `start_mm` (floor
// mm; the robot's first position): the arena's closed-off parts drop out. Returns
// false, changing nothing, when no disc centre fits within a radius of `start_mm`.
bool RestrictToReachable(ArenaRaster* arena, const Point2d& start_mm,
                         double robot_diameter_mm);

// What the robot sweeps as it moves: a disc of its diameter (default), or a
// rectangle `width_mm` across and `length_mm` along its direction of motion (a
// square or rectangular robot, or a tool of its own width).
struct Footprint {
  enum class Shape { kDisc, kRectangle };
  Shape shape = Shape::kDisc;
  double diameter_mm = 55.0;
  double width_mm = 55.0, length_mm = 55.0;
  bool IsValid(std::string* error) const;
};

// Path composite: a count per pixel of how many path segments' footprints (the
// footprint swept between consecutive positions, so fast motion leaves no gaps) cover
// it. CV_16U on the arena's raster. Positions are floor mm.
cv::Mat PathComposite(const std::vector<std::optional<Point2d>>& path_mm,
                      const Footprint& footprint, const RectifyOptions& raster);
// The same with a disc of `diameter_mm`.
cv::Mat PathComposite(const std::vector<std::optional<Point2d>>& path_mm,
                      double diameter_mm, const RectifyOptions& raster);

// ||Pm||: the coverable area cut into strips of width dx along x; each strip's
// length is the extent (in y) of its coverable pixels; the sum, in mm.
double StripMinimalPath(const ArenaRaster& arena, double dx_mm);

// A composite (CV_16U pass counts or a CV_8U mask) as a picture: obstacles black,
// floor the robot cannot sweep light grey, covered floor green, darker the more
// passes, the rest white.
cv::Mat ShadeComposite(const cv::Mat& composite, const ArenaRaster& arena);

struct RealRunMetrics {
  double covered_mm2 = 0, coverable_mm2 = 0;
  PathMetrics metrics;  // C, ||Pa||, ||Pm||, L0, L
};

RealRunMetrics ComputeRealRunMetrics(const ArenaRaster& arena, const cv::Mat& composite,
                                     double path_length_mm, double dx_mm);

}  // namespace topocover
