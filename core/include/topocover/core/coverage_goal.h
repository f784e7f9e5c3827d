// A goal a run's percentage coverage C and normalised path length L are held to:
// C at least `min_coverage` and L at most `max_l` (issue 18's, the defaults: C >= 0.95
// and L <= 1.2). floor-oracle's choice among strip directions and the arenas test read
// it from here; scripts/arena_runs.py holds the same two numbers for the scripts' tables.
#pragma once

#include <optional>
#include <string>

namespace topocover {

struct CoverageGoal {
  double min_coverage = 0.95;  // C, a fraction of the coverable floor
  double max_l = 1.2;          // L

  // Both finite, C's in [0, 1], L's positive.
  bool IsValid(std::string* error) const;
  // Whether a run of C `coverage` and L `l` meets it; a run with no L (nothing
  // covered) does not.
  bool MetBy(double coverage, std::optional<double> l) const {
    return coverage >= min_coverage && l && *l <= max_l;
  }
  // "C >= 0.95 and L <= 1.2".
  std::string Describe() const;
};

}  // namespace topocover
