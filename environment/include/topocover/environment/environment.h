// An environment in the plain-text format of docs/environment-format.md: a grid
// size and obstacles drawn as straight lines and filled circles, plus an optional
// start. Coordinates are in cells, or in millimetres after `units mm`.
#pragma once

#include "topocover/core/heading.h"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace topocover {

enum class LengthUnit { kCells, kMillimetres };

// A straight obstacle: every cell the segment passes through is an obstacle.
struct LineShape {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  friend bool operator==(const LineShape&, const LineShape&) = default;
};

// A filled disc: every cell whose centre lies within r of (cx, cy).
struct CircleShape {
  double cx = 0.0, cy = 0.0, r = 0.0;
  friend bool operator==(const CircleShape&, const CircleShape&) = default;
};

using Shape = std::variant<LineShape, CircleShape>;

struct StartSpec {
  double x = 0.0, y = 0.0;
  Heading heading = Heading::kNorth;
  friend bool operator==(const StartSpec&, const StartSpec&) = default;
};

struct Environment {
  LengthUnit unit = LengthUnit::kCells;
  // Grid size in `unit`s (default 50 x 50 cells).
  double width = 50.0;
  double height = 50.0;
  // Obstacles in the order they were given.
  std::vector<Shape> shapes;
  // The start, if given; otherwise the southernmost, then westernmost, cell the
  // robot may stand on, facing north.
  std::optional<StartSpec> start;
  // `origin X Y`: the floor coordinates (in the environment's unit) of the grid's
  // south-west corner, which put an arena file and a floor calibration in one frame.
  std::optional<Point2d> origin;
  // `wall W`: how thick (in the environment's unit) the walls that `line` draws
  // are, centred on their lines. Absent: 0, a line is a wall's surface and the floor
  // up to it is free (the emulator, the renderer and the evaluation all read it so;
  // the grid simulator marks the cells a line passes through either way).
  std::optional<double> wall;

  // Where statements came from, for errors found after parsing (a start cell the
  // robot may not stand on). Not part of equality.
  std::string source;
  int size_line = 0;
  int start_line = 0;

  friend bool operator==(const Environment& a, const Environment& b) {
    return a.unit == b.unit && a.width == b.width && a.height == b.height &&
           a.shapes == b.shapes && a.start == b.start && a.origin == b.origin &&
           a.wall == b.wall;
  }
};

// The largest grid side accepted, in cells.
inline constexpr int kMaxGridSideCells = 20000;

}  // namespace topocover
