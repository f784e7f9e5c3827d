#include "topocover/core/heading.h"

namespace topocover {

std::string_view ToString(Heading heading) {
  switch (heading) {
    case Heading::kNorth:
      return "N";
    case Heading::kEast:
      return "E";
    case Heading::kSouth:
      return "S";
    case Heading::kWest:
      return "W";
  }
  return "?";
}

std::optional<Heading> HeadingFromString(std::string_view text) {
  if (text.size() != 1) return std::nullopt;
  switch (text[0]) {
    case 'N':
    case 'n':
      return Heading::kNorth;
    case 'E':
    case 'e':
      return Heading::kEast;
    case 'S':
    case 's':
      return Heading::kSouth;
    case 'W':
    case 'w':
      return Heading::kWest;
    default:
      return std::nullopt;
  }
}

}  // namespace topocover
