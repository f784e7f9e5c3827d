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
  if (free_views_to_clear < 0) {
    if (error) *error = "the free views that clear an obstacle must not be negative";
    return false;
  }
  return true;
}

void FreeSpaceBelief::VisitSafeCellsFrom(
    CellIndex from, const std::function<bool(CellIndex)>& visit) const {
  // From `from` whatever the belief holds of it: the robot stands there (a cell a
  // reading or a bump marked later may have an obstacle in a corner the body's disc
  // leaves).
  // A stamp per cell marks the cells this search has seen; nothing is cleared.
  if (search_stamp_.size() != state_.size()) {
    search_stamp_.assign(state_.size(), 0);
    search_generation_ = 0;
  }
  if (++search_generation_ == 0) {
    std::fill(search_stamp_.begin(), search_stamp_.end(), 0);
    search_generation_ = 1;
  }
  const std::uint32_t gen = search_generation_;
  auto mark = [&](CellIndex c) {
    const int gi = c.i + origin_u_, gj = c.j + origin_v_;
    if (!state_.Contains(gi, gj)) return false;
    std::uint32_t& s = search_stamp_[state_.Index(gi, gj)];
    if (s == gen) return false;
    s = gen;
    return true;
  };
  std::vector<CellIndex> queue{from};
  mark(from);
  for (std::size_t k = 0; k < queue.size(); ++k) {
    if (!visit(queue[k])) return;
    for (int d = 0; d < 4; ++d) {
      const CellIndex s = DirStep(d);
      const CellIndex n{queue[k].i + s.i, queue[k].j + s.j};
      if (IsSafe(n) && mark(n)) queue.push_back(n);
    }
  }
}

FreeSpaceBelief::FreeSpaceBelief(const RobotDescription& robot,
                                 const FreeSpaceBeliefOptions& options)
    : options_(options), state_(64, 64, CellState::kUnknown), visits_(64, 64, 0) {
  origin_u_ = 32;
  origin_v_ = 32;
  for (const RangeSensorSpec& spec : robot.sensors) {
    const SectorField field{spec.bearing_rad, spec.half_width_rad,
                            spec.max_range / options.cell_size};
    const std::vector<StencilCell> cells = FieldCells(field);
    std::array<std::vector<Entry>, 4> per_dir;
    for (int d = 0; d < 4; ++d) {
      const CellIndex f = DirStep(d), l = DirStep(d + 1);
      for (const StencilCell& c : cells) {
        per_dir[d].push_back(
            {c.forward * f.i + c.left * l.i, c.forward * f.j + c.left * l.j, c.distance});
      }
    }
    stencils_.push_back(std::move(per_dir));
    ranges_.push_back(field.range_cells);
  }
}

void FreeSpaceBelief::Grow(CellIndex c) {
  const int gi = c.i + origin_u_, gj = c.j + origin_v_;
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
  for (int j = 0; j < state_.height(); ++j) {
    for (int i = 0; i < state_.width(); ++i) {
      state(i + shift_i, j + shift_j) = state_(i, j);
      visits(i + shift_i, j + shift_j) = visits_(i, j);
    }
  }
  state_ = std::move(state);
  visits_ = std::move(visits);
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
      const CellIndex n{c.i + di, c.j + dj};
      if (State(n) != CellState::kFree) return false;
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
    if (options_.free_views_to_clear > 0) never_clear_.insert(Key(c));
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
  // Obstacle evidence wins over free here (see free_views_to_clear).
  if (s != CellState::kUnknown) return;
  s = CellState::kFree;
  ReleaseConstraintsOf(c);
}

void FreeSpaceBelief::MarkObstacle(CellIndex c) {
  EnsureContains(c);
  CellState& s = state_(c.i + origin_u_, c.j + origin_v_);
  if (s == CellState::kObstacle) return;
  s = CellState::kObstacle;
  // The ties this cell was part of are explained now.
  ReleaseConstraintsOf(c);
}

bool FreeSpaceBelief::Clearable(CellIndex c) const {
  return options_.free_views_to_clear > 0 && State(c) == CellState::kObstacle &&
         !Settled(c);
}

bool FreeSpaceBelief::Settled(CellIndex c) const {
  return !never_clear_.empty() && never_clear_.contains(Key(c));
}

void FreeSpaceBelief::CountNamed(CellIndex c) {
  if (options_.free_views_to_clear > 0 && !Settled(c)) --free_views_[Key(c)];
}

void FreeSpaceBelief::CountSeenFree(const std::vector<CellIndex>& seen_free) {
  for (const CellIndex& c : seen_free) {
    if (State(c) != CellState::kObstacle || Settled(c)) continue;
    const auto it = free_views_.try_emplace(Key(c), 0).first;
    if (++it->second < options_.free_views_to_clear) continue;
    free_views_.erase(it);
    never_clear_.insert(Key(c));
    ++cleared_obstacles_;
    state_(c.i + origin_u_, c.j + origin_v_) = CellState::kFree;
  }
}

void FreeSpaceBelief::Kill(std::size_t id) {
  alive_[id] = false;
  --live_constraints_;
  std::vector<CellIndex>().swap(constraints_[id]);
}

void FreeSpaceBelief::Resolve(std::size_t id) {
  if (!alive_[id]) return;
  std::vector<CellIndex> unknown;
  std::vector<CellIndex> obstacles;
  for (const CellIndex& c : constraints_[id]) {
    const CellState s = State(c);
    if (s == CellState::kObstacle) obstacles.push_back(c);
    // A cell cleared by free views is still a candidate.
    if (s == CellState::kUnknown || (s == CellState::kFree && Settled(c)))
      unknown.push_back(c);
  }
  if (!obstacles.empty() || unknown.size() <= 1) {
    // Explained by a known obstacle, or pinned down to the one cell left.
    Kill(id);
    if (obstacles.empty() && unknown.size() == 1) {
      const CellIndex c = unknown[0];
      if (State(c) == CellState::kFree) {
        // Cleared once and named again: an obstacle for good.
        state_(c.i + origin_u_, c.j + origin_v_) = CellState::kObstacle;
      } else {
        MarkObstacle(c);
        if (within_range_[id]) CountNamed(c);
      }
    }
  }
}

void FreeSpaceBelief::Integrate(const MapPose& pose,
                                const std::vector<RangeReading>& readings) {
  const std::size_t n = std::min(readings.size(), stencils_.size());
  const double tol = options_.range_tolerance / options_.cell_size;
  const int dir = ((pose.dir % 4) + 4) % 4;
  std::vector<std::size_t> created;
  const bool count_views = options_.free_views_to_clear > 0;
  std::vector<CellIndex> seen_free;
  for (std::size_t k = 0; k < n; ++k) {
    const std::optional<double>& reading = readings[k].distance;
    const double d = reading ? *reading / options_.cell_size : 0.0;
    std::vector<CellIndex> tied;
    const std::vector<Entry>& entries = stencils_[k][dir];
    if (entries.empty()) continue;
    // Cells already proven free are tested in place: most of every field is.
    for (const Entry& e : entries) {
      const CellIndex c{pose.cell.i + e.du, pose.cell.j + e.dv};
      if (!reading || e.distance < d - tol) {
        const int gi = c.i + origin_u_, gj = c.j + origin_v_;
        if (state_.Contains(gi, gj)) {
          const std::size_t idx = state_.Index(gi, gj);
          if (state_.data()[idx] == CellState::kFree) continue;
          if (count_views && state_.data()[idx] == CellState::kObstacle) {
            seen_free.push_back(c);
            continue;
          }
        }
        MarkFree(c);
      } else if (e.distance <= d + tol) {
        tied.push_back(c);
      } else {
        break;
      }
    }
    if (reading && tied.empty() && d + tol < entries.front().distance) {
      // Nearer than every cell of the field (a short sensor and something inside
      // the robot's own cell's reach): the obstacle is between the robot and the
      // field's nearest cells, which are blocked.
      for (const Entry& e : entries) {
        if (e.distance > entries.front().distance) break;
        tied.push_back({pose.cell.i + e.du, pose.cell.j + e.dv});
      }
    }
    if (!reading || tied.empty()) continue;
    // A reading beyond the sensor's range (a robot may report one) may come from
    // past the field's last cells: it marks what it names, but no free view has
    // to outweigh it.
    const bool within_range = d <= ranges_[k];
    if (count_views && within_range) {
      // Explained by obstacles already known: each is named again.
      for (const CellIndex& c : tied) {
        if (State(c) == CellState::kObstacle) CountNamed(c);
      }
    }
    created.push_back(constraints_.size());
    constraints_.push_back(std::move(tied));
    alive_.push_back(true);
    within_range_.push_back(within_range);
    ++live_constraints_;
    const std::size_t id = constraints_.size() - 1;
    Resolve(id);
    if (alive_[id]) {
      for (const CellIndex& c : constraints_[id]) {
        if (State(c) == CellState::kUnknown) constraints_of_cell_[Key(c)].push_back(id);
      }
    }
  }
  // Fields later in this sweep may have settled what an earlier tie waited for.
  for (std::size_t id : created) Resolve(id);
  if (count_views) CountSeenFree(seen_free);
}

}  // namespace topocover
