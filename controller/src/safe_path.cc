#include "topocover/controller/safe_path.h"

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <queue>
#include <unordered_map>

namespace topocover {
namespace {

std::uint64_t Key(CellIndex c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.i)) << 32) |
         static_cast<std::uint32_t>(c.j);
}

}  // namespace

std::optional<std::vector<CellIndex>> SafePath(const FreeSpaceBelief& belief, CellIndex from,
                                               int start_dir, CellIndex to) {
  if (from == to) return std::vector<CellIndex>{};
  if (!belief.IsSafe(to)) return std::nullopt;
  // A* over (cell, direction); a move costs kMove, a quarter turn 1, so the fewest
  // moves win and turns only break ties. Manhattan distance is admissible.
  constexpr int kMove = 64;
  struct State {
    CellIndex cell;
    int dir;
  };
  auto skey = [](CellIndex c, int d) { return Key(c) * 4 + static_cast<std::uint64_t>(d); };
  using Item = std::pair<int, std::uint64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::unordered_map<std::uint64_t, int> g;
  std::unordered_map<std::uint64_t, std::pair<std::uint64_t, State>> parent;
  std::unordered_map<std::uint64_t, State> states;
  auto h = [&](CellIndex c) { return kMove * (std::abs(c.i - to.i) + std::abs(c.j - to.j)); };
  const std::uint64_t k0 = skey(from, start_dir);
  g[k0] = 0;
  states[k0] = {from, start_dir};
  open.push({h(from), k0});
  while (!open.empty()) {
    const auto [f, k] = open.top();
    open.pop();
    const State s = states[k];
    const int gs = g[k];
    if (f - h(s.cell) > gs) continue;
    if (s.cell == to) {
      std::vector<CellIndex> path;
      for (std::uint64_t cur = k; cur != k0;) {
        const State& cs = states[cur];
        if (path.empty() || path.back() != cs.cell) path.push_back(cs.cell);
        cur = parent[cur].first;
      }
      std::reverse(path.begin(), path.end());
      // Turn-only states repeat a cell; drop `from` if it slipped in.
      path.erase(std::remove(path.begin(), path.end(), from), path.end());
      return path;
    }
    for (int d = 0; d < 4; ++d) {
      const int turns = std::min((d - s.dir + 4) % 4, (s.dir - d + 4) % 4);
      const CellIndex step = DirStep(d);
      const CellIndex next{s.cell.i + step.i, s.cell.j + step.j};
      if (!belief.IsSafe(next)) continue;
      const int ng = gs + turns + kMove;
      const std::uint64_t nk = skey(next, d);
      auto it = g.find(nk);
      if (it != g.end() && it->second <= ng) continue;
      g[nk] = ng;
      states[nk] = {next, d};
      parent[nk] = {k, s};
      open.push({ng + h(next), nk});
    }
  }
  return std::nullopt;
}

std::optional<std::vector<CellIndex>> PathToNearestUnvisited(const FreeSpaceBelief& belief,
                                                             CellIndex from) {
  std::unordered_map<std::uint64_t, CellIndex> parent;
  std::deque<CellIndex> queue{from};
  parent[Key(from)] = from;
  while (!queue.empty()) {
    const CellIndex c = queue.front();
    queue.pop_front();
    if (c != from && belief.Visits(c) == 0) {
      std::vector<CellIndex> path;
      for (CellIndex p = c; p != from; p = parent[Key(p)]) path.push_back(p);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (int d = 0; d < 4; ++d) {
      const CellIndex step = DirStep(d);
      const CellIndex n{c.i + step.i, c.j + step.j};
      if (parent.count(Key(n)) || !belief.IsSafe(n)) continue;
      parent[Key(n)] = c;
      queue.push_back(n);
    }
  }
  return std::nullopt;
}

}  // namespace topocover
