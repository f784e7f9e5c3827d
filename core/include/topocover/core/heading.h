// The four compass headings of a grid robot. North is +y, east is +x.
#pragma once

#include "topocover/core/geometry.h"

#include <optional>
#include <string_view>

namespace topocover {

enum class Heading { kNorth = 0, kEast = 1, kSouth = 2, kWest = 3 };

// "N", "E", "S", "W".
std::string_view ToString(Heading heading);
// Accepts N, E, S, W (either case); nullopt for anything else.
std::optional<Heading> HeadingFromString(std::string_view text);

inline Heading TurnedLeft(Heading h) {
  return static_cast<Heading>((static_cast<int>(h) + 3) % 4);
}
inline Heading TurnedRight(Heading h) {
  return static_cast<Heading>((static_cast<int>(h) + 1) % 4);
}
inline Heading Reversed(Heading h) {
  return static_cast<Heading>((static_cast<int>(h) + 2) % 4);
}

// Unit step of a heading in cells.
inline CellIndex HeadingStep(Heading h) {
  switch (h) {
    case Heading::kNorth:
      return {0, 1};
    case Heading::kEast:
      return {1, 0};
    case Heading::kSouth:
      return {0, -1};
    case Heading::kWest:
      return {-1, 0};
  }
  return {0, 0};
}

// Heading as an angle counter-clockwise from east, in radians (north = pi/2).
inline double HeadingAngle(Heading h) {
  switch (h) {
    case Heading::kNorth:
      return std::numbers::pi / 2;
    case Heading::kEast:
      return 0.0;
    case Heading::kSouth:
      return -std::numbers::pi / 2;
    case Heading::kWest:
      return std::numbers::pi;
  }
  return 0.0;
}

}  // namespace topocover
