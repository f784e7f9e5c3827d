#include "topocover/core/clearance.h"

namespace topocover {

Grid<std::uint8_t> StandableCells(const Grid<std::uint8_t>& obstacle, int clearance) {
  const int w = obstacle.width(), h = obstacle.height(), r = clearance;
  Grid<std::uint8_t> standable(w, h, 0);
  for (int j = r; j + r < h; ++j) {
    for (int i = r; i + r < w; ++i) {
      bool clear = true;
      for (int dj = -r; dj <= r && clear; ++dj) {
        for (int di = -r; di <= r; ++di) {
          if (obstacle(i + di, j + dj)) {
            clear = false;
            break;
          }
        }
      }
      standable(i, j) = clear ? 1 : 0;
    }
  }
  return standable;
}

}  // namespace topocover
