// A dense row-major 2-D grid of values: cell (i, j) with i the column (east) and j
// the row (north), stored at index j * width + i. Memory is width * height * sizeof(T).
#pragma once

#include "topocover/core/geometry.h"

#include <cassert>
#include <cstddef>
#include <vector>

namespace topocover {

template <typename T>
class Grid {
 public:
  Grid() = default;
  Grid(int width, int height, const T& fill = T{})
      : width_(width),
        height_(height),
        cells_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {
    assert(width >= 0 && height >= 0);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return cells_.size(); }

  bool Contains(int i, int j) const {
    return i >= 0 && j >= 0 && i < width_ && j < height_;
  }
  bool Contains(CellIndex c) const { return Contains(c.i, c.j); }

  std::size_t Index(int i, int j) const {
    assert(Contains(i, j));
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(i);
  }

  T& operator()(int i, int j) { return cells_[Index(i, j)]; }
  const T& operator()(int i, int j) const { return cells_[Index(i, j)]; }
  T& operator[](CellIndex c) { return cells_[Index(c.i, c.j)]; }
  const T& operator[](CellIndex c) const { return cells_[Index(c.i, c.j)]; }

  const std::vector<T>& data() const { return cells_; }
  std::vector<T>& data() { return cells_; }

  friend bool operator==(const Grid&, const Grid&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> cells_;
};

}  // namespace topocover
