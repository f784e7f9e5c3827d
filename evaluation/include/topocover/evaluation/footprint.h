// What a robot sweeps of the floor as it moves.
#pragma once

#include <string>

namespace topocover {

// A disc of its diameter (default), or a rectangle `width_mm` across and `length_mm`
// along its direction of motion (a square or rectangular robot, or a tool of its own
// width).
struct Footprint {
  enum class Shape { kDisc, kRectangle };
  Shape shape = Shape::kDisc;
  double diameter_mm = 55.0;
  double width_mm = 55.0, length_mm = 55.0;
  bool IsValid(std::string* error) const;
};

}  // namespace topocover
