// The cells a sector-shaped range sensor sees, for a robot standing at a cell
// centre on a grid of square cells: every cell centre (other than the robot's own)
// within the range and inside the sector of bearings [bearing - half_width,
// bearing + half_width), nearest first. A centre exactly on the clockwise edge is
// inside, on the counter-clockwise edge outside, so sectors that tile the disc
// assign every centre to exactly one sensor.
//
// Shared by the grid simulator (which senses with it) and the controller (which
// interprets readings with it), so both agree on what a sector is.
#pragma once

#include <vector>

namespace topocover {

struct SectorField {
  double bearing_rad = 0.0;     // centre of the field, counter-clockwise from forward
  double half_width_rad = 0.0;  // half the field's angular width
  double range_cells = 0.0;     // farthest centre distance seen, inclusive
};

struct StencilCell {
  int forward = 0;  // cells ahead of the robot
  int left = 0;     // cells to its left
  double distance = 0.0;
};

// Whether a centre at (forward, left) lies in the field's sector (ignoring range).
bool InSector(const SectorField& field, double forward, double left);

// Every cell of the field, nearest first (ties in a fixed order).
std::vector<StencilCell> SectorCells(const SectorField& field);

// Fields narrower than this (a laser's beam) may pass between cell centres.
inline constexpr double kNarrowFieldHalfWidthRad = 0.0873;  // 5 degrees

// The cells a reading of the field tells about: SectorCells, and for a narrow field
// also every cell whose square its centre line crosses within range (so a beam
// that slips between centres still names the cells it passed through); nearest
// first by centre distance. For fields at least 10 degrees wide, SectorCells.
std::vector<StencilCell> FieldCells(const SectorField& field);

}  // namespace topocover
