#include "topocover/controller/boustrophedon_oracle.h"

#include "topocover/core/clearance.h"

#include <algorithm>
#include <deque>
#include <limits>

namespace topocover {
namespace {

struct Strip {
  int x, y0, y1;  // column x, rows y0..y1 inclusive
};

// Shortest 4-connected paths over standable cells from `from`: the predecessor of
// every reached cell (-1 unreached), as grid indices.
std::vector<int> Bfs(const Grid<std::uint8_t>& ok, CellIndex from) {
  std::vector<int> parent(ok.size(), -1);
  const int w = ok.width();
  std::deque<int> queue{static_cast<int>(ok.Index(from.i, from.j))};
  parent[queue.front()] = queue.front();
  while (!queue.empty()) {
    const int k = queue.front();
    queue.pop_front();
    const int i = k % w, j = k / w;
    static constexpr int kD[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : kD) {
      const int ni = i + d[0], nj = j + d[1];
      if (!ok.Contains(ni, nj) || !ok(ni, nj)) continue;
      const int nk = static_cast<int>(ok.Index(ni, nj));
      if (parent[nk] >= 0) continue;
      parent[nk] = k;
      queue.push_back(nk);
    }
  }
  return parent;
}

std::vector<CellIndex> PathTo(const std::vector<int>& parent, int w, CellIndex to) {
  std::vector<CellIndex> path;
  int k = to.j * w + to.i;
  while (parent[k] != k) {
    path.push_back({k % w, k / w});
    k = parent[k];
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

BoustrophedonOracle::BoustrophedonOracle(const Grid<std::uint8_t>& obstacle,
                                         CellIndex start, Heading heading)
    : heading_(heading) {
  const int w = obstacle.width(), h = obstacle.height();
  // The clearance rule, and the standable cells reachable from the start.
  Grid<std::uint8_t> ok = StandableCells(obstacle);
  plan_.push_back(start);
  transit_.push_back(false);
  if (!ok.Contains(start) || !ok[start]) {
    failure_ = "the start is not a cell the robot may stand on";
    return;
  }
  {
    const std::vector<int> reach = Bfs(ok, start);
    for (std::size_t k = 0; k < ok.size(); ++k) ok.data()[k] = reach[k] >= 0;
  }
  // Strips: maximal runs of each column; cells: chains of strips overlapping one
  // to one in consecutive columns.
  std::vector<std::vector<Strip>> columns(w);
  for (int i = 0; i < w; ++i) {
    for (int j = 0; j < h; ++j) {
      if (!ok(i, j)) continue;
      int e = j;
      while (e + 1 < h && ok(i, e + 1)) ++e;
      columns[i].push_back({i, j, e});
      j = e;
    }
  }
  auto overlaps = [](const Strip& a, const Strip& b) {
    return a.y0 <= b.y1 && b.y0 <= a.y1;
  };
  std::vector<std::vector<Strip>> cells;
  std::vector<std::vector<int>> cell_of(w);
  for (int i = 0; i < w; ++i) {
    cell_of[i].assign(columns[i].size(), -1);
    for (std::size_t s = 0; s < columns[i].size(); ++s) {
      int joined = -1;
      if (i > 0) {
        int left = -1, count = 0;
        for (std::size_t p = 0; p < columns[i - 1].size(); ++p) {
          if (overlaps(columns[i - 1][p], columns[i][s])) {
            left = static_cast<int>(p);
            ++count;
          }
        }
        if (count == 1) {
          int right = 0;
          for (const Strip& q : columns[i]) right += overlaps(columns[i - 1][left], q);
          if (right == 1) joined = cell_of[i - 1][left];
        }
      }
      if (joined < 0) {
        joined = static_cast<int>(cells.size());
        cells.emplace_back();
      }
      cells[joined].push_back(columns[i][s]);
      cell_of[i][s] = joined;
    }
  }
  cells_ = static_cast<int>(cells.size());
  // Cover: the nearest uncovered cell, entered at the nearest end of its first or
  // last strip, zigzagged strip by strip with shortest transitions.
  Grid<std::uint8_t> covered(w, h, 0);
  covered[start] = 1;
  std::vector<bool> done(cells.size(), false);
  CellIndex at = start;
  auto go = [&](const std::vector<CellIndex>& path, bool transit) {
    for (const CellIndex& c : path) {
      plan_.push_back(c);
      transit_.push_back(transit);
      covered[c] = 1;
    }
    if (!path.empty()) at = path.back();
  };
  for (std::size_t remaining = cells.size(); remaining > 0; --remaining) {
    const std::vector<int> parent = Bfs(ok, at);
    int best = -1;
    bool reverse = false;
    CellIndex entry{};
    std::size_t best_len = std::numeric_limits<std::size_t>::max();
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (done[c]) continue;
      const Strip& first = cells[c].front();
      const Strip& last = cells[c].back();
      const CellIndex ends[4] = {
          {first.x, first.y0}, {first.x, first.y1}, {last.x, last.y0}, {last.x, last.y1}};
      for (int e = 0; e < 4; ++e) {
        const std::size_t len = PathTo(parent, w, ends[e]).size();
        if (len < best_len) {
          best_len = len;
          best = static_cast<int>(c);
          reverse = e >= 2 && cells[c].size() > 1;
          entry = ends[e];
        }
      }
    }
    if (best < 0) break;
    done[best] = true;
    go(PathTo(parent, w, entry), true);
    std::vector<Strip> strips = cells[best];
    if (reverse) std::reverse(strips.begin(), strips.end());
    for (const Strip& s : strips) {
      // Enter the strip at its end nearest (by path) to where the robot is, and
      // run to the other end.
      const std::vector<int> p = Bfs(ok, at);
      const CellIndex lo{s.x, s.y0}, hi{s.x, s.y1};
      const std::vector<CellIndex> to_lo = PathTo(p, w, lo), to_hi = PathTo(p, w, hi);
      const bool from_lo = to_lo.size() <= to_hi.size();
      go(from_lo ? to_lo : to_hi, true);
      std::vector<CellIndex> run;
      if (from_lo) {
        for (int y = s.y0 + 1; y <= s.y1; ++y) run.push_back({s.x, y});
      } else {
        for (int y = s.y1 - 1; y >= s.y0; --y) run.push_back({s.x, y});
      }
      go(run, false);
    }
  }
}

std::string_view BoustrophedonOracle::Behaviour() const {
  if (next_ >= plan_.size()) return "done";
  return transit_[next_] ? "transit" : "strip";
}

PlannerStatus BoustrophedonOracle::Step(Robot& robot) {
  if (!failure_.empty()) return PlannerStatus::kFailed;
  if (next_ >= plan_.size()) return PlannerStatus::kFinished;
  const CellIndex from = plan_[next_ - 1], to = plan_[next_];
  Heading want = Heading::kNorth;
  if (to.i > from.i) want = Heading::kEast;
  if (to.i < from.i) want = Heading::kWest;
  if (to.j < from.j) want = Heading::kSouth;
  if (heading_ != want) {
    if (TurnedLeft(heading_) == want) {
      robot.TurnLeft();
      heading_ = TurnedLeft(heading_);
    } else {
      robot.TurnRight();
      heading_ = TurnedRight(heading_);
    }
    return PlannerStatus::kRunning;
  }
  if (robot.Forward(1.0).bumped) {
    failure_ = "bumped: the known grid and the world disagree";
    return PlannerStatus::kFailed;
  }
  ++next_;
  return next_ >= plan_.size() ? PlannerStatus::kFinished : PlannerStatus::kRunning;
}

}  // namespace topocover
