// A region of the floor in millimetres, computed exactly with GEOS (libgeos, the
// geometry engine of PostGIS and Shapely): polygons with holes, their boolean
// operations, buffers (Minkowski sums with a disc) and areas. The real-run metrics
// are areas of such regions, so they do not depend on any raster resolution; rasters
// are only drawings of them (`Rasterise`).
//
// Circular arcs (discs, buffers' rounded ends) are approximated by chords whose sag
// is at most `arc_tolerance_mm`: a disc of radius r loses at most about
// 2 pi r * tolerance of its area (0.004% of a 55 mm disc at the default 0.001 mm).
// GEOS stays inside the .cc: a FloorRegion is a plain value (immutable, cheap to
// copy) and its outlines come out as vectors of points.
#pragma once

#include "topocover/core/geometry.h"

#include <memory>
#include <vector>

namespace topocover {

// One polygon of a region: its outer ring and its holes (rings not closed: the last
// point is not a repeat of the first).
struct FloorPolygon {
  std::vector<Point2d> outer;
  std::vector<std::vector<Point2d>> holes;
};

class FloorRegion {
 public:
  // The empty region.
  FloorRegion();

  // The axis-aligned rectangle [min, max] (empty when min is not below max).
  static FloorRegion Rectangle(const Point2d& min_mm, const Point2d& max_mm);
  // A simple polygon (at least three points, any orientation).
  static FloorRegion Polygon(const std::vector<Point2d>& ring_mm);
  // The disc of `radius_mm` around `centre_mm`.
  static FloorRegion Disc(const Point2d& centre_mm, double radius_mm,
                          double arc_tolerance_mm);
  // The points within `radius_mm` of the polyline through `points_mm` (round ends and
  // joins): what a disc of that radius sweeps moving along it. One point gives a disc.
  static FloorRegion PolylineSweep(const std::vector<Point2d>& points_mm,
                                   double radius_mm, double arc_tolerance_mm);
  // The rectangle `half_width_mm` either side of the segment a-b, extended by
  // `half_width_mm` past both ends (square ends: walls that meet at a right angle
  // join without a notch).
  static FloorRegion SegmentBody(const Point2d& a_mm, const Point2d& b_mm,
                                 double half_width_mm);
  // The union of many regions (GEOS's cascaded union).
  static FloorRegion UnionOf(const std::vector<FloorRegion>& regions);
  // The convex hull of a set of points.
  static FloorRegion ConvexHull(const std::vector<Point2d>& points_mm);

  FloorRegion Union(const FloorRegion& other) const;
  FloorRegion Intersection(const FloorRegion& other) const;
  FloorRegion Difference(const FloorRegion& other) const;
  // Grown (distance > 0: the Minkowski sum with a disc) or shrunk (< 0) by
  // |distance_mm|, rounded corners.
  FloorRegion Buffer(double distance_mm, double arc_tolerance_mm) const;

  // A deep copy: regions share their geometry, which GEOS does not promise to read
  // safely from two threads at once; give each thread its own.
  FloorRegion Clone() const;

  bool Empty() const;
  double AreaMm2() const;
  // Its separate parts, one polygon each.
  std::vector<FloorRegion> Components() const;
  // Whether the point lies in the region or on its boundary.
  bool Covers(const Point2d& p_mm) const;
  // The distance from the point to the region (0 inside).
  double DistanceTo(const Point2d& p_mm) const;
  std::vector<FloorPolygon> Polygons() const;

 private:
  struct Geometry;
  explicit FloorRegion(std::shared_ptr<const Geometry> g);
  std::shared_ptr<const Geometry> g_;
};

}  // namespace topocover
