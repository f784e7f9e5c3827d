#include "topocover/core/coverage_metrics.h"

#include <cassert>

namespace topocover {

PathMetrics ComputePathMetrics(double covered, double coverable, double actual_path,
                               double minimal_path) {
  assert(covered >= 0.0 && covered <= coverable);
  PathMetrics m;
  m.coverage = coverable > 0.0 ? covered / coverable : 0.0;
  m.path_length = actual_path;
  m.minimal_path_length = minimal_path;
  if (minimal_path > 0.0) {
    m.l0 = actual_path / minimal_path;
    if (m.coverage > 0.0) m.l = actual_path / (m.coverage * minimal_path);
  }
  return m;
}

double GridMinimalPathLength(long long reachable_cells) {
  return reachable_cells > 0 ? static_cast<double>(reachable_cells - 1) : 0.0;
}

}  // namespace topocover
