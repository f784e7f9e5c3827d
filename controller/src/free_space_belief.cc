#include "topocover/controller/free_space_belief.h"

#include <algorithm>
#include <cmath>

namespace topocover {

bool FreeSpaceBeliefOptions::IsValid(std::string* error) const {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    if (error) *error = "the strip step (map cell size) must be positive";
    return false;
  }
  if (clearance_cells < 0 || clearance_cells > 10) {
    if (error) *error = "clearance must be 0 to 10 cells";
    return false;
  }
  if (!(range_tolerance >= 0.0)) {
    if (error) *error = "range tolerance must not be negative";
    return false;
  }
  return true;
}

bool FreeSpaceBelief::IsPresumed(CellIndex c) const {
  const int gi = c.i + origin_u_, gj = c.j + origin_v_;
  return presumed_.Contains(gi, gj) && presumed_(gi, gj) != 0;
}

FreeSpaceBelief::FreeSpaceBelief(const RobotDescription& robot,
                                 const FreeSpaceBeliefOptions& options)
    : options_(options),
      state_(64, 64, CellState::kUnknown),
      visits_(64, 64, 0),
      presumed_(64, 64, 0) {
  origin_u_ = 32;
  origin_v_ = 32;
  for (const RangeSensorSpec& spec : robot.sensors) {
    const SectorField field{spec.bearing_rad, spec.half_width_rad,
                            spec.max_range / options.cell_size};
    const std::vector<StencilCell> cells = SectorCells(field);
    std::array<std::vector<Entry>, 4> per_dir;
    for (int d = 0; d < 4; ++d) {
      const CellIndex f = DirStep(d), l = DirStep(d + 1);
      for (const StencilCell& c : cells) {
        per_dir[d].push_back(
            {c.forward * f.i + c.left * l.i, c.forward * f.j + c.left * l.j, c.distance});
      }
    }
    stencils_.push_back(std::move(per_dir));
    max_range_cells_.push_back(field.range_cells);
  }
}

void FreeSpaceBelief::EnsureContains(CellIndex c) {
  const int gi = c.i + origin_u_, gj = c.j + origin_v_;
  if (state_.Contains(gi, gj)) return;
  // Grow to at least double, keeping a margin around the new cell.
  const int margin = 32;
  const int lo_i = std::min(0, gi - margin), lo_j = std::min(0, gj - margin);
  const int hi_i = std::max(state_.width(), gi + margin + 1);
  const int hi_j = std::max(state_.height(), gj + margin + 1);
  const int w = std::max(hi_i - lo_i, 2 * state_.width());
  const int h = std::max(hi_j - lo_j, 2 * state_.height());
  const int shift_i = gi < 0 ? -lo_i + (w - (hi_i - lo_i)) / 2 : 0;
  const int shift_j = gj < 0 ? -lo_j + (h - (hi_j - lo_j)) / 2 : 0;
  Grid<CellState> state(w, h, CellState::kUnknown);
  Grid<std::uint32_t> visits(w, h, 0);
  Grid<std::uint8_t> presumed(w, h, 0);
  for (int j = 0; j < state_.height(); ++j) {
    for (int i = 0; i < state_.width(); ++i) {
      state(i + shift_i, j + shift_j) = state_(i, j);
      visits(i + shift_i, j + shift_j) = visits_(i, j);
      presumed(i + shift_i, j + shift_j) = presumed_(i, j);
    }
  }
  state_ = std::move(state);
  visits_ = std::move(visits);
  presumed_ = std::move(presumed);
  origin_u_ += shift_i;
  origin_v_ += shift_j;
}

CellState FreeSpaceBelief::State(CellIndex c) const {
  const int gi = c.i + origin_u_, gj = c.j + origin_v_;
  return state_.Contains(gi, gj) ? state_(gi, gj) : CellState::kUnknown;
}

bool FreeSpaceBelief::IsSafe(CellIndex c) const {
  const int r = options_.clearance_cells;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) {
      if (State({c.i + di, c.j + dj}) != CellState::kFree) return false;
    }
  }
  return true;
}

std::uint32_t FreeSpaceBelief::Visits(CellIndex c) const {
  const int gi = c.i + origin_u_, gj = c.j + origin_v_;
  return visits_.Contains(gi, gj) ? visits_(gi, gj) : 0;
}

void FreeSpaceBelief::AddVisit(CellIndex c) {
  EnsureContains(c);
  ++visits_(c.i + origin_u_, c.j + origin_v_);
}

void FreeSpaceBelief::SetState(CellIndex c, CellState s) {
  if (s == CellState::kFree) {
    MarkFree(c);
  } else if (s == CellState::kObstacle) {
    MarkObstacle(c);
  } else {
    EnsureContains(c);
    state_(c.i + origin_u_, c.j + origin_v_) = s;
  }
}

void FreeSpaceBelief::AssumeSafe(CellIndex cell) {
  const int r = options_.clearance_cells;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) MarkFree({cell.i + di, cell.j + dj});
  }
}

void FreeSpaceBelief::Presume(CellIndex c, CellState s) {
  EnsureContains(c);
  const std::size_t k = state_.Index(c.i + origin_u_, c.j + origin_v_);
  if (state_.data()[k] != CellState::kUnknown) return;
  state_.data()[k] = s;
  presumed_.data()[k] = 1;
  if (s == CellState::kFree) ReleaseConstraintsOf(c);
}

void FreeSpaceBelief::ReleaseConstraintsOf(CellIndex c) {
  if (auto it = constraints_of_cell_.find(Key(c)); it != constraints_of_cell_.end()) {
    const std::vector<std::size_t> ids = std::move(it->second);
    constraints_of_cell_.erase(it);
    for (std::size_t id : ids) Resolve(id);
  }
}

void FreeSpaceBelief::MarkFree(CellIndex c) {
  EnsureContains(c);
  const std::size_t k = state_.Index(c.i + origin_u_, c.j + origin_v_);
  CellState& s = state_.data()[k];
  // Proven obstacle evidence wins over free: a conflict can only come from noise,
  // and standing next to a doubtful cell is what must be avoided. A presumption
  // gives way to proof.
  if (presumed_.data()[k]) {
    presumed_.data()[k] = 0;
    s = CellState::kFree;
    return;
  }
  if (s != CellState::kUnknown) return;
  s = CellState::kFree;
  ReleaseConstraintsOf(c);
}

void FreeSpaceBelief::MarkObstacle(CellIndex c) {
  EnsureContains(c);
  const std::size_t k = state_.Index(c.i + origin_u_, c.j + origin_v_);
  const bool was_obstacle = state_.data()[k] == CellState::kObstacle;
  state_.data()[k] = CellState::kObstacle;
  presumed_.data()[k] = 0;
  if (was_obstacle || !options_.presume_continuity) return;
  // A new obstacle may let a pending tie beside it be presumed.
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if (!di && !dj) continue;
      auto it = constraints_of_cell_.find(Key({c.i + di, c.j + dj}));
      if (it == constraints_of_cell_.end()) continue;
      const std::vector<std::size_t> ids = it->second;  // Resolve may edit the index
      for (std::size_t id : ids) Resolve(id);
    }
  }
}

void FreeSpaceBelief::Resolve(std::size_t id) {
  if (!alive_[id]) return;
  int unknown = 0;
  CellIndex last{};
  for (const CellIndex& c : constraints_[id]) {
    const CellState s = State(c);
    if (s == CellState::kObstacle) {  // already explained
      alive_[id] = false;
      --live_constraints_;
      std::vector<CellIndex>().swap(constraints_[id]);
      return;
    }
    if (s == CellState::kUnknown) {
      ++unknown;
      last = c;
    }
  }
  if (unknown <= 1) {
    alive_[id] = false;
    --live_constraints_;
    if (unknown == 1) MarkObstacle(last);
  } else if (options_.presume_continuity) {
    // Several tied candidates, none known. Presume obstacles continue: the
    // candidates touching a known obstacle are the obstacle, the others free.
    // Only a candidate beside (4-adjacent to) a proven obstacle counts as
    // touching, and only a candidate with no obstacle, proven or presumed, among
    // its 8 neighbours as apart; anything else stays unknown.
    std::vector<CellIndex> touching, apart;
    bool undecided = false;
    for (const CellIndex& c : constraints_[id]) {
      if (State(c) != CellState::kUnknown) continue;
      bool beside_proven = false, near_any = false;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if (!di && !dj) continue;
          const CellIndex n{c.i + di, c.j + dj};
          if (State(n) != CellState::kObstacle) continue;
          near_any = true;
          if ((di == 0 || dj == 0) && !IsPresumed(n)) beside_proven = true;
        }
      }
      if (beside_proven) {
        touching.push_back(c);
      } else if (!near_any) {
        apart.push_back(c);
      } else {
        undecided = true;
      }
    }
    if (undecided) return;
    // Only the tie of two diagonal neighbours, the pattern a wall makes with the
    // cell beside it; a tie of cells far apart (two parallel walls seen
    // symmetrically ahead) says nothing about which one is there.
    if (touching.size() != 1 || apart.size() != 1 ||
        std::abs(touching[0].i - apart[0].i) != 1 || std::abs(touching[0].j - apart[0].j) != 1) {
      return;
    }
    if (!touching.empty() && !apart.empty()) {
      alive_[id] = false;
      --live_constraints_;
      ++presumptions_;
      for (const CellIndex& c : touching) Presume(c, CellState::kObstacle);
      for (const CellIndex& c : apart) Presume(c, CellState::kFree);
    }
  }
  if (!alive_[id]) std::vector<CellIndex>().swap(constraints_[id]);
}

void FreeSpaceBelief::Integrate(const MapPose& pose, const std::vector<RangeReading>& readings) {
  const std::size_t n = std::min(readings.size(), stencils_.size());
  const double tol = options_.range_tolerance / options_.cell_size;
  const int dir = ((pose.dir % 4) + 4) % 4;
  for (std::size_t k = 0; k < n; ++k) {
    const std::optional<double>& reading = readings[k].distance;
    const double d = reading ? *reading / options_.cell_size : 0.0;
    std::vector<CellIndex> tied;
    for (const Entry& e : stencils_[k][dir]) {
      const CellIndex c{pose.cell.i + e.du, pose.cell.j + e.dv};
      if (!reading || e.distance < d - tol) {
        MarkFree(c);
      } else if (e.distance <= d + tol) {
        tied.push_back(c);
      } else {
        break;
      }
    }
    if (!reading || tied.empty()) continue;
    constraints_.push_back(std::move(tied));
    alive_.push_back(true);
    ++live_constraints_;
    const std::size_t id = constraints_.size() - 1;
    Resolve(id);
    if (alive_[id]) {
      for (const CellIndex& c : constraints_[id]) {
        if (State(c) == CellState::kUnknown) constraints_of_cell_[Key(c)].push_back(id);
      }
    }
  }
}

}  // namespace topocover
