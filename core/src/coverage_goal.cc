#include "topocover/core/coverage_goal.h"

#include <cmath>
#include <sstream>

namespace topocover {

bool CoverageGoal::IsValid(std::string* error) const {
  if (!(min_coverage >= 0.0 && min_coverage <= 1.0)) {
    if (error) *error = "the goal's C must be a fraction in [0, 1]";
    return false;
  }
  if (!(max_l > 0.0) || !std::isfinite(max_l)) {
    if (error) *error = "the goal's L must be a positive number";
    return false;
  }
  return true;
}

std::string CoverageGoal::Describe() const {
  std::ostringstream out;
  out << "C >= " << min_coverage << " and L <= " << max_l;
  return out.str();
}

}  // namespace topocover
