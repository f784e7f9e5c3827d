#include "topocover/evaluation/floor_region.h"

#include <geos_c.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace topocover {
namespace {

// GEOS reports notices and errors through handlers; a failed call also returns
// null, which Check turns into an exception, so the messages are not kept.
void OnGeosMessage(const char* /*fmt*/, ...) {}

// One GEOS context per thread (the _r API: a context is not shared across threads).
GEOSContextHandle_t Context() {
  struct Holder {
    GEOSContextHandle_t h = GEOS_init_r();
    Holder() {
      GEOSContext_setNoticeHandler_r(h, OnGeosMessage);
      GEOSContext_setErrorHandler_r(h, OnGeosMessage);
    }
    ~Holder() { GEOS_finish_r(h); }
  };
  thread_local Holder holder;
  return holder.h;
}

// A GEOS result that must exist: a null one is a GEOS failure on valid input, a
// programmer's error here (the inputs are built valid).
GEOSGeometry* Check(GEOSGeometry* g, const char* what) {
  if (!g) throw std::runtime_error(std::string("GEOS failed in ") + what);
  return g;
}

// A polygon's rings read as the boundaries of areas and their overlaps united (GEOS's
// "structure" method): the area a buffer meant, where the "linework" method would
// toggle overlapping parts into holes.
GEOSGeometry* MakeValidAreas(const GEOSGeometry* g) {
  GEOSContextHandle_t h = Context();
  GEOSMakeValidParams* p = GEOSMakeValidParams_create_r(h);
  GEOSMakeValidParams_setMethod_r(h, p, GEOS_MAKE_VALID_STRUCTURE);
  GEOSMakeValidParams_setKeepCollapsed_r(h, p, 0);
  GEOSGeometry* out = GEOSMakeValidWithParams_r(h, g, p);
  GEOSMakeValidParams_destroy_r(h, p);
  return out;
}

// Floating-point noise can make GEOS's exact overlay give up (a TopologyException,
// "unable to assign free hole to a shell"), most often on an invalid polygon: GEOS's
// buffer of a path that doubles back on itself within that noise can come out as one.
// Then the operands are made valid (MakeValidAreas) and the operation tried again,
// on a 1 nm precision grid if need be (areas move by far less than the arcs' chords
// move them). `op(operands, grid)` runs the overlay, exactly where `grid` is 0. Null
// only when every try fails.
template <std::size_t N, class Op>
GEOSGeometry* RobustOverlay(const std::array<const GEOSGeometry*, N>& in, Op op) {
  if (GEOSGeometry* out = op(in, 0.0)) return out;
  GEOSContextHandle_t h = Context();
  std::array<GEOSGeometry*, N> made{};
  std::array<const GEOSGeometry*, N> valid{};
  bool all = true;
  for (std::size_t k = 0; k < N; ++k) {
    made[k] = MakeValidAreas(in[k]);
    valid[k] = made[k];
    all = all && made[k];
  }
  GEOSGeometry* out = nullptr;
  if (all) {
    out = op(valid, 0.0);
    if (!out) out = op(valid, 1e-6);
  }
  for (GEOSGeometry* g : made)
    if (g) GEOSGeom_destroy_r(h, g);
  return out;
}

using Overlay = GEOSGeometry* (*)(GEOSContextHandle_t, const GEOSGeometry*,
                                  const GEOSGeometry*);
using PrecOverlay = GEOSGeometry* (*)(GEOSContextHandle_t, const GEOSGeometry*,
                                      const GEOSGeometry*, double);
// A two-operand overlay (union, intersection, difference) by RobustOverlay.
GEOSGeometry* RobustBinary(Overlay exact, PrecOverlay on_grid, const GEOSGeometry* a,
                           const GEOSGeometry* b) {
  GEOSContextHandle_t h = Context();
  return RobustOverlay<2>({a, b}, [&](const auto& g, double grid) {
    return grid > 0 ? on_grid(h, g[0], g[1], grid) : exact(h, g[0], g[1]);
  });
}

GEOSGeometry* Ring(const std::vector<Point2d>& pts) {
  GEOSContextHandle_t h = Context();
  std::vector<double> xy;
  xy.reserve(2 * pts.size() + 2);
  for (const Point2d& p : pts) {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  xy.push_back(pts.front().x);
  xy.push_back(pts.front().y);
  GEOSCoordSequence* seq =
      GEOSCoordSeq_copyFromBuffer_r(h, xy.data(), xy.size() / 2, 0, 0);
  return Check(GEOSGeom_createLinearRing_r(h, seq), "ring");
}

GEOSGeometry* Line(const std::vector<Point2d>& pts) {
  GEOSContextHandle_t h = Context();
  std::vector<double> xy;
  xy.reserve(2 * pts.size());
  for (const Point2d& p : pts) {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  GEOSCoordSequence* seq =
      GEOSCoordSeq_copyFromBuffer_r(h, xy.data(), xy.size() / 2, 0, 0);
  return Check(GEOSGeom_createLineString_r(h, seq), "line");
}

// How many chord segments per quarter circle keep a circle of `radius_mm` within
// `tol` of its chords (at least 4).
int QuadrantSegments(double radius_mm, double tol) {
  if (!(radius_mm > 0) || !(tol > 0) || tol >= radius_mm) return 4;
  const double n = std::numbers::pi / std::acos(1.0 - tol / radius_mm);
  return std::clamp(static_cast<int>(std::ceil(n / 4.0)), 4, 4096);
}

std::vector<Point2d> RingPoints(const GEOSGeometry* ring) {
  GEOSContextHandle_t h = Context();
  const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(h, ring);
  unsigned int n = 0;
  GEOSCoordSeq_getSize_r(h, seq, &n);
  std::vector<Point2d> out;
  for (unsigned int k = 0; k + 1 < n; ++k) {  // the closing repeat left out
    Point2d p;
    GEOSCoordSeq_getXY_r(h, seq, k, &p.x, &p.y);
    out.push_back(p);
  }
  return out;
}

}  // namespace

struct FloorRegion::Geometry {
  GEOSGeometry* g = nullptr;
  explicit Geometry(GEOSGeometry* geometry) : g(geometry) {}
  ~Geometry() { GEOSGeom_destroy_r(Context(), g); }
  Geometry(const Geometry&) = delete;
  Geometry& operator=(const Geometry&) = delete;
};

FloorRegion::FloorRegion()
    : FloorRegion(std::make_shared<const Geometry>(
          Check(GEOSGeom_createEmptyPolygon_r(Context()), "empty"))) {}

FloorRegion::FloorRegion(std::shared_ptr<const Geometry> g) : g_(std::move(g)) {}

FloorRegion FloorRegion::Rectangle(const Point2d& lo, const Point2d& hi) {
  if (!(lo.x < hi.x && lo.y < hi.y)) return FloorRegion();
  return Polygon({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}});
}

FloorRegion FloorRegion::Polygon(const std::vector<Point2d>& ring) {
  if (ring.size() < 3) return FloorRegion();
  GEOSContextHandle_t h = Context();
  GEOSGeometry* p = Check(GEOSGeom_createPolygon_r(h, Ring(ring), nullptr, 0), "polygon");
  if (!GEOSisValid_r(h, p)) {
    GEOSGeometry* fixed = Check(GEOSMakeValid_r(h, p), "make valid");
    GEOSGeom_destroy_r(h, p);
    p = fixed;
  }
  return FloorRegion(std::make_shared<const Geometry>(p));
}

FloorRegion FloorRegion::Disc(const Point2d& c, double r, double tol) {
  if (!(r > 0)) return FloorRegion();
  return PolylineSweep({c}, r, tol);
}

FloorRegion FloorRegion::PolylineSweep(const std::vector<Point2d>& pts, double r,
                                       double tol) {
  if (pts.empty() || !(r > 0)) return FloorRegion();
  GEOSContextHandle_t h = Context();
  GEOSGeometry* src = nullptr;
  if (pts.size() == 1) {
    src = Check(GEOSGeom_createPointFromXY_r(h, pts[0].x, pts[0].y), "point");
  } else {
    src = Line(pts);
  }
  GEOSBufferParams* bp = GEOSBufferParams_create_r(h);
  GEOSBufferParams_setEndCapStyle_r(h, bp, GEOSBUF_CAP_ROUND);
  GEOSBufferParams_setJoinStyle_r(h, bp, GEOSBUF_JOIN_ROUND);
  GEOSBufferParams_setQuadrantSegments_r(h, bp, QuadrantSegments(r, tol));
  GEOSGeometry* out = Check(GEOSBufferWithParams_r(h, src, bp, r), "sweep");
  GEOSBufferParams_destroy_r(h, bp);
  GEOSGeom_destroy_r(h, src);
  if (GEOSisValid_r(h, out) != 1) {
    // A path doubling back on itself within floating-point noise can come out of the
    // buffer as an invalid polygon, on which later overlays give up.
    GEOSGeometry* valid = Check(MakeValidAreas(out), "sweep made valid");
    GEOSGeom_destroy_r(h, out);
    out = valid;
  }
  return FloorRegion(std::make_shared<const Geometry>(out));
}

FloorRegion FloorRegion::SegmentBody(const Point2d& a, const Point2d& b, double hw) {
  if (!(hw > 0)) return FloorRegion();
  const double len = Distance(a, b);
  if (len <= 0) {
    return Rectangle({a.x - hw, a.y - hw}, {a.x + hw, a.y + hw});
  }
  const double ux = (b.x - a.x) / len, uy = (b.y - a.y) / len;
  const Point2d a0{a.x - hw * ux, a.y - hw * uy}, b0{b.x + hw * ux, b.y + hw * uy};
  const double nx = -uy * hw, ny = ux * hw;
  return Polygon({{a0.x + nx, a0.y + ny},
                  {a0.x - nx, a0.y - ny},
                  {b0.x - nx, b0.y - ny},
                  {b0.x + nx, b0.y + ny}});
}

FloorRegion FloorRegion::UnionOf(const std::vector<FloorRegion>& regions) {
  if (regions.empty()) return FloorRegion();
  GEOSContextHandle_t h = Context();
  std::vector<GEOSGeometry*> parts;
  parts.reserve(regions.size());
  for (const FloorRegion& r : regions) parts.push_back(GEOSGeom_clone_r(h, r.g_->g));
  GEOSGeometry* coll = Check(
      GEOSGeom_createCollection_r(h, GEOS_GEOMETRYCOLLECTION, parts.data(), parts.size()),
      "collection");
  GEOSGeometry* out = RobustOverlay<1>({coll}, [h](const auto& g, double grid) {
    return grid > 0 ? GEOSUnaryUnionPrec_r(h, g[0], grid) : GEOSUnaryUnion_r(h, g[0]);
  });
  GEOSGeom_destroy_r(h, coll);
  return FloorRegion(std::make_shared<const Geometry>(Check(out, "union")));
}

FloorRegion FloorRegion::ConvexHull(const std::vector<Point2d>& pts) {
  if (pts.size() < 3) return FloorRegion();
  GEOSContextHandle_t h = Context();
  GEOSGeometry* line = Line(pts);
  GEOSGeometry* hull = Check(GEOSConvexHull_r(h, line), "hull");
  GEOSGeom_destroy_r(h, line);
  if (GEOSGeomTypeId_r(h, hull) != GEOS_POLYGON) {  // collinear points: no area
    GEOSGeom_destroy_r(h, hull);
    return FloorRegion();
  }
  return FloorRegion(std::make_shared<const Geometry>(hull));
}

FloorRegion FloorRegion::Union(const FloorRegion& o) const {
  return FloorRegion(std::make_shared<const Geometry>(
      Check(RobustBinary(GEOSUnion_r, GEOSUnionPrec_r, g_->g, o.g_->g), "union")));
}

FloorRegion FloorRegion::Intersection(const FloorRegion& o) const {
  return FloorRegion(std::make_shared<const Geometry>(
      Check(RobustBinary(GEOSIntersection_r, GEOSIntersectionPrec_r, g_->g, o.g_->g),
            "intersection")));
}

FloorRegion FloorRegion::Difference(const FloorRegion& o) const {
  return FloorRegion(std::make_shared<const Geometry>(
      Check(RobustBinary(GEOSDifference_r, GEOSDifferencePrec_r, g_->g, o.g_->g),
            "difference")));
}

FloorRegion FloorRegion::Buffer(double d, double tol) const {
  if (d == 0) return *this;
  GEOSContextHandle_t h = Context();
  GEOSBufferParams* bp = GEOSBufferParams_create_r(h);
  GEOSBufferParams_setJoinStyle_r(h, bp, GEOSBUF_JOIN_ROUND);
  GEOSBufferParams_setQuadrantSegments_r(h, bp, QuadrantSegments(std::abs(d), tol));
  GEOSGeometry* out = GEOSBufferWithParams_r(h, g_->g, bp, d);
  GEOSBufferParams_destroy_r(h, bp);
  return FloorRegion(std::make_shared<const Geometry>(Check(out, "buffer")));
}

FloorRegion FloorRegion::Clone() const {
  return FloorRegion(std::make_shared<const Geometry>(
      Check(GEOSGeom_clone_r(Context(), g_->g), "clone")));
}

bool FloorRegion::Empty() const { return GEOSisEmpty_r(Context(), g_->g) == 1; }

double FloorRegion::AreaMm2() const {
  double a = 0;
  GEOSArea_r(Context(), g_->g, &a);
  return a;
}

std::vector<FloorRegion> FloorRegion::Components() const {
  GEOSContextHandle_t h = Context();
  std::vector<FloorRegion> out;
  const int n = GEOSGetNumGeometries_r(h, g_->g);
  for (int k = 0; k < n; ++k) {
    const GEOSGeometry* part = GEOSGetGeometryN_r(h, g_->g, k);
    if (GEOSisEmpty_r(h, part)) continue;
    const int type = GEOSGeomTypeId_r(h, part);
    if (type == GEOS_POLYGON) {
      out.push_back(
          FloorRegion(std::make_shared<const Geometry>(GEOSGeom_clone_r(h, part))));
    } else if (type == GEOS_MULTIPOLYGON || type == GEOS_GEOMETRYCOLLECTION) {
      const FloorRegion sub(std::make_shared<const Geometry>(GEOSGeom_clone_r(h, part)));
      for (FloorRegion& c : sub.Components()) out.push_back(std::move(c));
    }
  }
  return out;
}

bool FloorRegion::Covers(const Point2d& p) const {
  GEOSContextHandle_t h = Context();
  GEOSGeometry* pt = Check(GEOSGeom_createPointFromXY_r(h, p.x, p.y), "point");
  const bool in = GEOSCovers_r(h, g_->g, pt) == 1;
  GEOSGeom_destroy_r(h, pt);
  return in;
}

double FloorRegion::DistanceTo(const Point2d& p) const {
  if (Empty()) return INFINITY;
  GEOSContextHandle_t h = Context();
  GEOSGeometry* pt = Check(GEOSGeom_createPointFromXY_r(h, p.x, p.y), "point");
  double d = INFINITY;
  GEOSDistance_r(h, g_->g, pt, &d);
  GEOSGeom_destroy_r(h, pt);
  return d;
}

std::vector<FloorPolygon> FloorRegion::Polygons() const {
  GEOSContextHandle_t h = Context();
  std::vector<FloorPolygon> out;
  for (const FloorRegion& c : Components()) {
    FloorPolygon p;
    p.outer = RingPoints(GEOSGetExteriorRing_r(h, c.g_->g));
    const int holes = GEOSGetNumInteriorRings_r(h, c.g_->g);
    for (int k = 0; k < holes; ++k)
      p.holes.push_back(RingPoints(GEOSGetInteriorRingN_r(h, c.g_->g, k)));
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace topocover
