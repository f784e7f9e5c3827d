// What the controller knows of the floor: a grid of map cells one strip step dx
// across, in the robot's start frame (cell (u, v): u strips forward of the start,
// v to its left), each unknown, free or obstacle, built from range readings alone,
// plus how often the robot has stood on each. The controller's perception; the
// topological map is built on top of it (docs/topological-controller.md).
//
// A reading of sensor k at distance d says: every cell centre of k's field nearer
// than d is free, and at least one at distance d is an obstacle. When several
// centres tie at d, the obstacle is pinned down later, when all but one of them
// are seen free (the constraint is kept until then). No reading: the whole field
// is free up to the sensor's range.
//
// Obstacle evidence wins over free by default: a conflict can only come from noise,
// and standing next to a doubtful cell is what must be avoided. With noisy sensors
// one reading within the range tolerance can name a free cell an obstacle for good
// (a reading past its sensor's range may name the field's last cell for one beyond
// it); there (`free_views_to_clear` > 0) an obstacle cell is cleared, once, when more
// readings have seen it free than have named it from within their range.
#pragma once

#include "topocover/controller/robot.h"
#include "topocover/core/grid.h"
#include "topocover/core/sensor_stencil.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace topocover {

// A pose on the map grid: a cell and one of four directions, 0 = +u (the start
// heading), 1 = +v (its left), 2 = -u, 3 = -v.
struct MapPose {
  CellIndex cell;
  int dir = 0;
  friend bool operator==(const MapPose&, const MapPose&) = default;
};

inline CellIndex DirStep(int dir) {
  static constexpr CellIndex kSteps[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  return kSteps[((dir % 4) + 4) % 4];
}

enum class CellState : std::uint8_t { kUnknown = 0, kFree = 1, kObstacle = 2 };

struct FreeSpaceBeliefOptions {
  // Size of one map cell in robot length units (the strip step dx).
  double cell_size = 1.0;
  // Cells of clearance the robot keeps from obstacles: a cell is safe to stand on
  // when every cell within this Chebyshev distance is known free.
  int clearance_cells = 1;
  // How close (length units) a reading must be to a cell centre's distance to
  // name that cell as the obstacle.
  double range_tolerance = 1e-6;
  // An obstacle cell seen free by this many more readings than named it an obstacle
  // becomes free again. A reading sees a cell free when the cell's centre lies in its
  // field nearer than the reading by more than the tolerance (or the sensor sees
  // nothing); it names the cell when the cell is, or is pinned down as, the obstacle
  // among its tied cells, and counts only from within the sensor's max_range. A cell is
  // cleared at most once (a reading that names it after that makes it an obstacle for
  // good), and an obstacle set by SetState (a contact) never. 0 = never (exact sensors:
  // the grid).
  int free_views_to_clear = 0;

  bool IsValid(std::string* error) const;
};

class FreeSpaceBelief {
 public:
  FreeSpaceBelief(const RobotDescription& robot, const FreeSpaceBeliefOptions& options);

  // Marks the cells within clearance of `cell` free: where the robot stands is
  // safe. Call it for the start cell.
  void AssumeSafe(CellIndex cell);
  // Folds one reading per sensor, taken at `pose`, into the belief.
  void Integrate(const MapPose& pose, const std::vector<RangeReading>& readings);

  CellState State(CellIndex c) const;
  // An obstacle cell that free views may still clear (free_views_to_clear > 0, not
  // set directly, not cleared once already).
  bool Clearable(CellIndex c) const;
  bool IsFree(CellIndex c) const { return State(c) == CellState::kFree; }
  // Every cell within clearance known free (proven or presumed).
  bool IsSafe(CellIndex c) const;
  std::uint32_t Visits(CellIndex c) const;
  void AddVisit(CellIndex c);
  bool IsSafeUnvisited(CellIndex c) const { return Visits(c) == 0 && IsSafe(c); }

  // Visits `from` (whatever it is held to be: the robot stands there), then the
  // safe cells 4-connected to it over safe cells, nearest (in moves) first, until
  // `visit` returns false.
  void VisitSafeCellsFrom(CellIndex from,
                          const std::function<bool(CellIndex)>& visit) const;

  // Set a cell's state directly (a contact; test hooks). An obstacle set here is
  // certain: no reading clears it.
  void SetState(CellIndex c, CellState s);

  int width() const { return state_.width(); }
  int height() const { return state_.height(); }
  CellIndex origin() const { return {origin_u_, origin_v_}; }
  std::size_t pending_constraints() const { return live_constraints_; }
  // Obstacle cells free views have cleared (free_views_to_clear).
  std::size_t cleared_obstacles() const { return cleared_obstacles_; }

 private:
  struct Entry {
    int du, dv;
    double distance;
  };
  void EnsureContains(CellIndex c) {
    if (!state_.Contains(c.i + origin_u_, c.j + origin_v_)) Grow(c);
  }
  void Grow(CellIndex c);
  void MarkFree(CellIndex c);
  void MarkObstacle(CellIndex c);
  void Resolve(std::size_t constraint);
  void Kill(std::size_t constraint);
  void ReleaseConstraintsOf(CellIndex c);
  // One reading named obstacle cell `c` (free_views_to_clear > 0 only).
  void CountNamed(CellIndex c);
  // No free view changes c any more: an obstacle set directly, or a cell cleared
  // once (still a candidate for readings' ties while free).
  bool Settled(CellIndex c) const;
  // Readings saw these obstacle cells free (a cell once per reading): clears those
  // seen free often enough.
  void CountSeenFree(const std::vector<CellIndex>& seen_free);
  static std::uint64_t Key(CellIndex c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.i)) << 32) |
           static_cast<std::uint32_t>(c.j);
  }

  FreeSpaceBeliefOptions options_;
  // stencils_[sensor][dir]: the field's cells in map offsets, nearest first.
  std::vector<std::array<std::vector<Entry>, 4>> stencils_;
  std::vector<double> ranges_;  // each sensor's max_range, in cells
  // Cell (u, v) is stored at (u + origin_u_, v + origin_v_).
  int origin_u_ = 0, origin_v_ = 0;
  Grid<CellState> state_;
  Grid<std::uint32_t> visits_;
  // Per obstacle cell: the readings that saw it free less those that named it
  // (only kept with free_views_to_clear > 0).
  std::unordered_map<std::uint64_t, int> free_views_;
  // Cells no free view clears: obstacles set directly, and cells cleared once.
  std::unordered_set<std::uint64_t> never_clear_;
  std::size_t cleared_obstacles_ = 0;
  // Scratch of VisitSafeCellsFrom.
  mutable std::vector<std::uint32_t> search_stamp_;
  mutable std::uint32_t search_generation_ = 0;
  // Readings whose obstacle is one of several tied cells, not yet pinned down.
  std::vector<std::vector<CellIndex>> constraints_;
  std::vector<bool> alive_;
  std::vector<bool> within_range_;  // the constraint's reading within its range
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> constraints_of_cell_;
  std::size_t live_constraints_ = 0;
};

}  // namespace topocover
