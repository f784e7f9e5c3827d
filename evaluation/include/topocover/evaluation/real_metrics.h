// C and L of a real run (reference section 4, thesis section 5.3.4), from exact
// floor regions (arena_floor.h, swept_region.h): C is the covered coverable area over
// the coverable area, ||Pm|| the coverable area cut into strips of width dx (their
// lengths' sum: the area over dx). Shares the metric definitions with the simulator
// (core/coverage_metrics.h). Rasters here are drawings of the regions, for images
// and for composites that are images by nature (the appearance composite).
#pragma once

#include "topocover/calibration/rectify.h"
#include "topocover/core/coverage_metrics.h"
#include "topocover/evaluation/arena_floor.h"
#include "topocover/evaluation/footprint.h"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace topocover {

// ||Pm|| (the thesis's figure 5.7, our reading): the coverable area divided into
// strips of width dx along the sweep; a strip's length is its area over dx, so a
// rectangle's strips are exactly its length and the sum is the area over dx,
// whatever the sweep's direction. In mm; 0 when dx is not positive.
double StripMinimalPath(double coverable_mm2, double dx_mm);

struct RealRunMetrics {
  double covered_mm2 = 0, coverable_mm2 = 0;
  PathMetrics metrics;  // C, ||Pa||, ||Pm||, L0, L
};

// From exact regions: `covered` is what the footprint swept (it is cut to the
// coverable floor here).
RealRunMetrics ComputeRealRunMetrics(const ArenaFloor& floor, const FloorRegion& covered,
                                     double path_length_mm, double dx_mm);

// Where the floor left uncovered lies: its area by distance from the coverable
// floor's edge (where the body touches a wall or an obstacle), in bands [from, to)
// mm; the last band has no end (to_mm infinite). A gap kept along the walls falls in
// the first bands, a region never entered in the last.
struct UncoveredBand {
  double from_mm = 0, to_mm = 0;
  double area_mm2 = 0;
};
// Bands between consecutive `bounds_mm`, from 0 and to no end; an error unless the
// bounds are finite, positive and increasing.
Result<std::vector<UncoveredBand>> UncoveredByEdgeDistance(
    const ArenaFloor& floor, const FloorRegion& covered,
    const std::vector<double>& bounds_mm = {5.0, 15.0, 30.0});

// The arena drawn on a raster of the floor: a pixel is set when its centre lies in
// the region.
struct ArenaRaster {
  RectifyOptions raster;  // mm per pixel and the arena's rectangle
  cv::Mat free;           // CV_8U, 255 on free floor
  cv::Mat coverable;      // CV_8U, 255 on coverable floor
};
// The raster over the arena's rectangle at `mm_per_px`; errors when it would be empty
// or larger than 40 megapixels.
Result<RectifyOptions> ArenaRasterOptions(const ArenaFloor& floor, double mm_per_px);
// Draws the floor as it is now (after RestrictToReachable, or cut to a view); errors
// as ArenaRasterOptions.
Result<ArenaRaster> DrawArena(const ArenaFloor& floor, double mm_per_px);

// A region drawn on `raster`: CV_8U, 255 where a pixel's centre lies in it.
cv::Mat RasteriseRegion(const FloorRegion& region, const RectifyOptions& raster);

// From a composite image on the arena's raster (CV_16U pass counts or a CV_8U mask,
// covered where non-zero): C is the covered coverable pixels over the coverable
// pixels; ||Pm|| still from the exact coverable area.
RealRunMetrics ComputeRealRunMetricsFromImage(const ArenaFloor& floor,
                                              const ArenaRaster& raster,
                                              const cv::Mat& composite,
                                              double path_length_mm, double dx_mm);

// Path composite: a count per pixel of how many path segments' footprints (the
// footprint swept between consecutive positions, so fast motion leaves no gaps) cover
// it. CV_16U on the raster. Positions are floor mm. A picture of the passes; C comes
// from SweptRegion.
cv::Mat PathComposite(const std::vector<std::optional<Point2d>>& path_mm,
                      const Footprint& footprint, const RectifyOptions& raster);
// The set pixels of PathComposite alone, drawn straight into one mask (CV_8U, 255):
// for C on a raster, where the passes are not needed.
cv::Mat SweptMask(const std::vector<std::optional<Point2d>>& path_mm,
                  const Footprint& footprint, const RectifyOptions& raster);
// The same with a disc of `diameter_mm`.
cv::Mat PathComposite(const std::vector<std::optional<Point2d>>& path_mm,
                      double diameter_mm, const RectifyOptions& raster);

// A composite (CV_16U pass counts or a CV_8U mask) as a picture: obstacles black,
// floor the robot cannot sweep light grey, covered floor green, darker the more
// passes, the rest white.
cv::Mat ShadeComposite(const cv::Mat& composite, const ArenaRaster& arena);

}  // namespace topocover
