#include "topocover/controller/safe_path.h"

#include <algorithm>
#include <cstdlib>
#include <queue>

namespace topocover {
namespace {

// Search state over the belief's grid, reused between calls: a generation stamp
// marks which entries belong to the current search, so nothing is cleared.
class Scratch {
 public:
  void Begin(const FreeSpaceBelief& belief, int layers) {
    w_ = belief.width();
    h_ = belief.height();
    origin_ = belief.origin();
    const std::size_t n =
        static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_) * layers;
    if (stamp_.size() < n) {
      stamp_.assign(n, 0);
      cost_.resize(n);
      parent_.resize(n);
      generation_ = 0;
    }
    if (++generation_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 1;
    }
  }
  // -1 outside the belief's grid (unknown there, so never safe).
  long Index(CellIndex c, int layer = 0) const {
    const int gi = c.i + origin_.i, gj = c.j + origin_.j;
    if (gi < 0 || gj < 0 || gi >= w_ || gj >= h_) return -1;
    return (static_cast<long>(layer) * h_ + gj) * w_ + gi;
  }
  CellIndex Cell(long index) const {
    const long plane = static_cast<long>(w_) * h_;
    const long k = index % plane;
    return {static_cast<int>(k % w_) - origin_.i, static_cast<int>(k / w_) - origin_.j};
  }
  int Layer(long index) const {
    return static_cast<int>(index / (static_cast<long>(w_) * h_));
  }
  bool Seen(long k) const { return stamp_[k] == generation_; }
  void Set(long k, int cost, long parent) {
    stamp_[k] = generation_;
    cost_[k] = cost;
    parent_[k] = parent;
  }
  int Cost(long k) const { return cost_[k]; }
  long Parent(long k) const { return parent_[k]; }

 private:
  int w_ = 0, h_ = 0;
  CellIndex origin_;
  std::vector<std::uint32_t> stamp_;
  std::vector<int> cost_;
  std::vector<long> parent_;
  std::uint32_t generation_ = 0;
};

Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

}  // namespace

std::optional<std::vector<CellIndex>> SafePath(const FreeSpaceBelief& belief,
                                               CellIndex from, int start_dir,
                                               CellIndex to) {
  if (from == to) return std::vector<CellIndex>{};
  if (!belief.IsSafe(to)) return std::nullopt;
  // A* over (cell, direction); a move costs kMove, a quarter turn 1, so the fewest
  // moves win and turns only break ties. Manhattan distance is admissible.
  constexpr int kMove = 64;
  Scratch& s = ThreadScratch();
  s.Begin(belief, 4);
  const long k0 = s.Index(from, ((start_dir % 4) + 4) % 4);
  if (k0 < 0) return std::nullopt;
  auto h = [&](CellIndex c) {
    return kMove * (std::abs(c.i - to.i) + std::abs(c.j - to.j));
  };
  using Item = std::pair<int, long>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  s.Set(k0, 0, -1);
  open.push({h(from), k0});
  while (!open.empty()) {
    const auto [f, k] = open.top();
    open.pop();
    const CellIndex cell = s.Cell(k);
    const int g = s.Cost(k);
    if (f - h(cell) > g) continue;  // stale entry
    if (cell == to) {
      std::vector<CellIndex> path;
      for (long cur = k; cur != k0; cur = s.Parent(cur)) path.push_back(s.Cell(cur));
      std::reverse(path.begin(), path.end());
      return path;
    }
    const int dir = s.Layer(k);
    for (int d = 0; d < 4; ++d) {
      const int turns = std::min((d - dir + 4) % 4, (dir - d + 4) % 4);
      const CellIndex step = DirStep(d);
      const CellIndex next{cell.i + step.i, cell.j + step.j};
      const long nk = s.Index(next, d);
      if (nk < 0 || !belief.IsSafe(next)) continue;
      const int ng = g + turns + kMove;
      if (s.Seen(nk) && s.Cost(nk) <= ng) continue;
      s.Set(nk, ng, k);
      open.push({ng + h(next), nk});
    }
  }
  return std::nullopt;
}

}  // namespace topocover
