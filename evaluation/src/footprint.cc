#include "topocover/evaluation/footprint.h"

#include <cmath>

namespace topocover {

bool Footprint::IsValid(std::string* error) const {
  auto ok_mm = [](double v) { return v > 0 && v <= 1e5 && std::isfinite(v); };
  const bool ok =
      shape == Shape::kDisc ? ok_mm(diameter_mm) : ok_mm(width_mm) && ok_mm(length_mm);
  if (!ok && error) *error = "the footprint's sizes must be in (0, 100000] mm";
  return ok;
}

}  // namespace topocover
