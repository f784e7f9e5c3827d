#include "topocover/evaluation/path_turns.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/point_xy.hpp>

#include <cmath>
#include <numbers>

namespace topocover {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgLine = bg::model::linestring<BgPoint>;

// Adds the turns and rotation of one unbroken piece of the path.
void AddPiece(const BgLine& piece, const PathTurnsOptions& o, PathTurns* out) {
  BgLine line;
  bg::simplify(piece, line, o.tolerance);
  // Consecutive repeats would give a heading of no direction.
  BgLine distinct;
  for (const BgPoint& p : line) {
    if (distinct.empty() || bg::get<0>(p) != bg::get<0>(distinct.back()) ||
        bg::get<1>(p) != bg::get<1>(distinct.back())) {
      distinct.push_back(p);
    }
  }
  for (std::size_t k = 1; k < distinct.size(); ++k) {
    if (bg::distance(distinct[k - 1], distinct[k]) >= o.min_strip_length) ++out->strips;
  }
  if (distinct.size() < 3) return;
  const double min_turn = o.min_turn_deg * std::numbers::pi / 180.0;
  double group = 0.0;  // the signed heading change of the turn being gathered
  auto close_group = [&] {
    if (std::abs(group) >= min_turn) ++out->turns;
    group = 0.0;
  };
  for (std::size_t k = 1; k + 1 < distinct.size(); ++k) {
    const double ax = bg::get<0>(distinct[k]) - bg::get<0>(distinct[k - 1]),
                 ay = bg::get<1>(distinct[k]) - bg::get<1>(distinct[k - 1]);
    const double bx = bg::get<0>(distinct[k + 1]) - bg::get<0>(distinct[k]),
                 by = bg::get<1>(distinct[k + 1]) - bg::get<1>(distinct[k]);
    const double change = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    out->rotation_rad += std::abs(change);
    // A segment longer than merge_length before this vertex ends the group before it.
    if (k > 1 && std::hypot(ax, ay) >= o.merge_length) close_group();
    group += change;
  }
  close_group();
}

}  // namespace

bool PathTurnsOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  // Boost's Douglas-Peucker keeps a collinear point at a tolerance of 0.
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    return fail("the turns' tolerance must be a positive length");
  if (!(merge_length >= 0) || !std::isfinite(merge_length))
    return fail("the turns' merge_length must not be negative");
  if (!(min_turn_deg > 0 && min_turn_deg <= 180))
    return fail("min_turn_deg must be in (0, 180]");
  if (!(min_strip_length > 0) || !std::isfinite(min_strip_length))
    return fail("min_strip_length must be a positive length");
  return true;
}

PathTurns CountTurns(const std::vector<std::optional<Point2d>>& path_mm,
                     const PathTurnsOptions& options) {
  PathTurns out;
  BgLine piece;
  for (const std::optional<Point2d>& p : path_mm) {
    if (!p) {
      AddPiece(piece, options, &out);
      piece.clear();
      continue;
    }
    piece.emplace_back(p->x, p->y);
  }
  AddPiece(piece, options, &out);
  return out;
}

}  // namespace topocover
