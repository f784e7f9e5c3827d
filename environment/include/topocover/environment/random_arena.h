// A seeded family of Khepera-scale arenas (400 to 1,000 mm) for trying the controller
// on floors it was not tuned on: convex and concave polygons with walls at any angle,
// regular polygons of 5 to 8 sides, rooms with boxes at any rotation and cylinders,
// and two rooms joined by a passage down to twice the body's width. The same seed
// gives the same arena on every machine (the generator's own arithmetic).
#pragma once

#include "topocover/environment/environment.h"

#include <cstdint>
#include <string>

namespace topocover {

struct RandomArenaOptions {
  double min_side_mm = 400.0;
  double max_side_mm = 1000.0;
  double body_mm = 55.0;  // passages at least twice this; the start clear of it
  bool IsValid(std::string* error) const;
};

struct RandomArena {
  Environment env;   // units mm, a start inside the floor the generator meant
  std::string kind;  // convex, concave, regular, boxes, passage
};

RandomArena MakeRandomArena(std::uint64_t seed, const RandomArenaOptions& options = {});

}  // namespace topocover
