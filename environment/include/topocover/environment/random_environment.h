// A seeded generator of random environments of lines and circles, for property
// tests and the planners' comparison: the same seed gives the same environment on
// every machine (the generator's own arithmetic, not std distributions).
#pragma once

#include "topocover/environment/environment.h"

#include <cstdint>

namespace topocover {

struct RandomEnvironmentOptions {
  int width = 50;
  int height = 50;
  // Obstacles drawn: uniformly min..max lines and min..max circles.
  int min_lines = 1, max_lines = 6;
  int min_circles = 0, max_circles = 4;
  // Line lengths and circle radii, in cells.
  double min_line_length = 4.0, max_line_length = 20.0;
  double min_radius = 1.0, max_radius = 5.0;

  // A square grid of `side` cells with the default's obstacle counts scaled by the
  // area (so the density of obstacles stays that of a 50 x 50 world).
  static RandomEnvironmentOptions Scaled(int side);
};

// Obstacles may wall off parts of the grid; the start is the default one (the
// southernmost, then westernmost cell the robot may stand on).
Environment RandomEnvironment(std::uint64_t seed,
                              const RandomEnvironmentOptions& options = {});

}  // namespace topocover
