// The coverage metrics of the source thesis (Wong 2006, section 5.1 and 5.3.4), one
// definition for the grid simulator, the emulator's truth and the video pipeline.
// See docs/metrics.md for the definitions and the reading we chose where the
// thesis's text was not available.
#pragma once

#include <optional>

namespace topocover {

struct PathMetrics {
  // Percentage coverage C = covered / coverable, in [0, 1].
  double coverage = 0.0;
  // ||Pa||: the actual path length (cell moves in the simulator, mm on a real robot).
  double path_length = 0.0;
  // ||Pm||: the minimal path length in the same unit as path_length.
  double minimal_path_length = 0.0;
  // L0 = ||Pa|| / ||Pm||, "normalised path length without scaling"; nullopt when
  // ||Pm|| is 0 (a world of one reachable cell).
  std::optional<double> l0;
  // L = ||Pa|| / (C ||Pm||) (our reading of the thesis's equations 5.1 to 5.3): it
  // charges an incomplete run for the area it left out; nullopt when C or ||Pm|| is 0.
  std::optional<double> l;
};

// `covered` and `coverable` are areas in any one unit (cells, mm^2); `actual_path`
// and `minimal_path` lengths in any one unit. Requires 0 <= covered <= coverable.
PathMetrics ComputePathMetrics(double covered, double coverable, double actual_path,
                               double minimal_path);

// ||Pm|| in the grid simulator: one move per reachable cell, no repeats, so
// reachable - 1 (0 when nothing is reachable).
double GridMinimalPathLength(long long reachable_cells);

}  // namespace topocover
