// The simulated range sensors (source thesis, section 6.2 and its figure 6.3):
// 8 sensors whose fields tile the disc around the robot with no overlap and no
// blind spot. Sensor k covers bearings [k*45, k*45 + 45) degrees, counter-clockwise
// from the heading (sensor 0 from straight ahead to front-left). Each reports the
// Euclidean distance from the robot's cell centre to the nearest obstacle cell
// centre in its field and within range, or nothing.
//
// Why the borders lie on the grid's axes and diagonals: then no two centres of one
// sector are equally far within 5 cells, so a reading up to that range names its
// cell. Sectors centred on the axes instead put the two cells at sqrt(5) beside
// the heading, (2, 1) and (1, 2), in one sector: beside a wall the cell that decides
// the next move is hidden by the wall's own cell at every range.
//
// Borders: a centre at bearing exactly k*45 belongs to sector k (fields are
// half-open, closed at their clockwise edge), so the cells straight ahead are
// sensor 0's and the front-left diagonal sensor 1's.
#pragma once

#include "topocover/controller/robot.h"
#include "topocover/core/grid.h"
#include "topocover/core/heading.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace topocover {

inline constexpr int kGridSensorCount = 8;

struct StencilEntry {
  int dx = 0;  // world offset east, cells
  int dy = 0;  // world offset north, cells
  double distance = 0.0;
};

class SectorStencil {
 public:
  // Every cell centre within `range_cells` (inclusive) of the robot's, per heading
  // and sector, nearest first.
  explicit SectorStencil(double range_cells);

  double range() const { return range_; }
  std::span<const StencilEntry> Sector(Heading heading, int sector) const {
    return entries_[static_cast<int>(heading)][sector];
  }
  // The farthest |dx| or |dy| of any entry.
  int reach() const { return reach_; }

  // The sector of a cell at `forward`, `left` cells in the robot's frame.
  static int SectorOf(double forward, double left);

  // The 8 sensor fields in the robot interface's terms.
  std::vector<RangeSensorSpec> Specs() const;

 private:
  double range_;
  int reach_;
  std::array<std::array<std::vector<StencilEntry>, kGridSensorCount>, 4> entries_;
};

// Fills one reading per sector for a robot at `cell` facing `heading`. Cells
// outside the grid count as obstacles.
void SenseSectors(const Grid<std::uint8_t>& obstacle, const SectorStencil& stencil,
                  CellIndex cell, Heading heading, std::vector<RangeReading>* readings);

}  // namespace topocover
