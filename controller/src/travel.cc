#include "travel.h"

#include "topocover/controller/landmark_detection.h"
#include "topocover/controller/safe_path.h"

#include <algorithm>
#include <cstdlib>

namespace topocover {
namespace {

std::pair<int, int> Key(CellIndex c) { return {c.i, c.j}; }

int DirBetween(CellIndex from, CellIndex to) {
  if (to.i > from.i) return 0;
  if (to.j > from.j) return 1;
  if (to.i < from.i) return 2;
  return 3;
}

int CityBlock(CellIndex a, CellIndex b) {
  return std::abs(a.i - b.i) + std::abs(a.j - b.j);
}

}  // namespace

std::optional<CellIndex> Travel::NextFrontierOrViewpoint(const FreeSpaceBelief& belief,
                                                         CellIndex from, bool* probe) {
  // A cell beside a reachable one, never stood on, with no known obstacle within
  // clearance but some unknown cell there, may be safe: the next untried safe cell
  // near it is where to sense it from.
  const int r = options_.clearance_cells;
  std::optional<CellIndex> found;
  belief.VisitSafeCellsFrom(from, [&](CellIndex p) {
    if (belief.Visits(p) == 0) {
      found = p;
      *probe = false;
      return false;
    }
    for (int d = 0; d < 4; ++d) {
      const CellIndex step = DirStep(d);
      const CellIndex c{p.i + step.i, p.j + step.j};
      if (belief.Visits(c) > 0 || belief.IsSafe(c)) continue;
      bool blocked = false, unknown = false;
      for (int dj = -r; dj <= r && !blocked; ++dj) {
        for (int di = -r; di <= r; ++di) {
          const CellState st = belief.State({c.i + di, c.j + dj});
          if (st == CellState::kObstacle) {
            blocked = true;
            break;
          }
          if (st == CellState::kUnknown) unknown = true;
        }
      }
      if (blocked || !unknown) continue;
      int best_cost = 0;
      for (int dj = -3; dj <= 3; ++dj) {
        for (int di = -3; di <= 3; ++di) {
          const CellIndex v{c.i + di, c.j + dj};
          if (!belief.IsSafe(v) || tried_viewpoints_.count({Key(c), Key(v)})) continue;
          const int cost =
              std::max(std::abs(di), std::abs(dj)) * 8 + std::abs(di) + std::abs(dj);
          if (!found || cost < best_cost) {
            found = v;
            best_cost = cost;
          }
        }
      }
      if (found) {
        *probe = true;
        tried_viewpoints_.insert({Key(c), Key(*found)});
        return false;
      }
    }
    return true;
  });
  return found;
}

std::optional<NodeId> Travel::NearestUncoveredByRoute(const FreeSpaceBelief& belief,
                                                      CellIndex from) {
  // Over known free space, nearest first: the first cell of a region on the map (a
  // column run holding an uncovered node). The map's edges are lower bounds of
  // their routes and misjudge which region is nearest; and a region is entered
  // where the robot first reaches it, not at the end its node marks.
  std::optional<NodeId> goal;
  belief.VisitSafeCellsFrom(from, [&](CellIndex c) {
    if (!belief.IsSafeUnvisited(c)) return true;
    const std::optional<CellRun> run = RunThrough(belief, c.j, c.i);
    for (int row = run->lo; row <= run->hi; ++row) {
      const std::optional<NodeId> region = map_.NodeAt({row, c.j});
      if (!region || map_.node(*region).kind != NodeKind::kUncovered) continue;
      goal = map_.NodeAtOrNew(c, NodeKind::kUncovered);
      map_.Connect(*region, *goal, EdgeKind::kVertical);
      return false;
    }
    return true;
  });
  return goal;
}

bool Travel::Plan(const FreeSpaceBelief& belief, CellIndex at,
                  TopologicalCoverageSummary& summary) {
  const NodeId here = map_.NodeAtOrNew(at, NodeKind::kJoint);
  map_.Connect(map_.last(), here, EdgeKind::kOpen);
  map_.set_last(here);
  std::vector<NodeId> path;
  if (map_.uncovered() > 0) {
    const std::optional<NodeId> goal = NearestUncoveredByRoute(belief, at);
    path = map_.PathToNearest(here, NodeKind::kUncovered, [&](NodeId n) {
      return goal ? n == *goal : belief.IsSafeUnvisited(map_.node(n).cell);
    });
    if (path.empty() && goal) {
      path = map_.PathToNearest(here, NodeKind::kUncovered, [&](NodeId n) {
        return belief.IsSafeUnvisited(map_.node(n).cell);
      });
    }
  }
  if (path.empty()) {
    // Every uncovered node is gone. A last look over the belief, nearest first,
    // for a safe cell never stood on (one no landmark announced), or failing
    // that, a cell that may be safe but is not proven, to look at from closer.
    bool probe = false;
    const std::optional<CellIndex> target = NextFrontierOrViewpoint(belief, at, &probe);
    if (!target) return false;
    probe_ = probe;
    ++(probe ? summary.probes : summary.frontier_recoveries);
    const NodeId goal =
        map_.NodeAtOrNew(*target, probe ? NodeKind::kJoint : NodeKind::kUncovered);
    map_.Connect(here, goal, EdgeKind::kOpen);
    path = {here, goal};
  } else {
    probe_ = false;
  }
  path_ = std::move(path);
  index_ = 1;
  return true;
}

Travel::Leg Travel::NextLeg(const FreeSpaceBelief& belief, const MapPose& pose,
                            TopologicalCoverageSummary& summary) {
  const NodeId goal = path_.back();
  if (index_ >= path_.size()) return Leg::Of(Leg::Kind::kArrived);
  if (!probe_ && !belief.IsSafeUnvisited(map_.node(goal).cell))
    return Leg::Of(Leg::Kind::kChooseAgain);  // covered on the way
  const NodeId from = path_[index_ - 1];
  NodeId to = path_[index_];
  std::optional<std::vector<CellIndex>> route;
  if (options_.shortcut_travel && index_ + 1 < path_.size()) {
    // The map path is followed edge by edge, except where the belief shows a direct
    // route to the goal no longer than the rest of the path (measured by the
    // edges' lengths, lower bounds of their routes).
    double rest = CityBlock(map_.node(to).cell, pose.cell);
    for (std::size_t k = index_; k + 1 < path_.size(); ++k)
      rest += CityBlock(map_.node(path_[k]).cell, map_.node(path_[k + 1]).cell);
    std::optional<std::vector<CellIndex>> direct =
        SafePath(belief, pose.cell, pose.dir, map_.node(goal).cell);
    if (direct && static_cast<double>(direct->size()) <= rest) {
      route = std::move(direct);
      to = goal;
      index_ = path_.size() - 1;
      ++summary.shortcuts;
    }
  }
  if (!route) route = SafePath(belief, pose.cell, pose.dir, map_.node(to).cell);
  if (!route) {
    map_.RemoveEdge(from, to);
    if (++replans_ > 100000) return Leg::Of(Leg::Kind::kStuck);
    return Leg::Of(Leg::Kind::kChooseAgain);
  }
  // Wall follow where the edge runs along an obstacle (a north or south edge), or
  // where the route passes an obstacle at the clearance distance beside the robot;
  // forward across open space.
  const std::optional<EdgeId> edge = map_.map().FindEdge(from, to);
  const bool wall_edge =
      edge && map_.map().edge(*edge).behaviour == Behaviour::kWallFollow;
  Leg leg = Leg::Of(Leg::Kind::kDrive);
  leg.route = std::move(*route);
  const int side = options_.clearance_cells + 1;
  CellIndex prev = pose.cell;
  for (const CellIndex& c : leg.route) {
    const CellIndex l = DirStep(DirBetween(prev, c) + 1);
    const bool beside =
        belief.State({c.i + side * l.i, c.j + side * l.j}) == CellState::kObstacle ||
        belief.State({c.i - side * l.i, c.j - side * l.j}) == CellState::kObstacle;
    leg.along_obstacle.push_back(wall_edge || beside);
    prev = c;
  }
  map_.set_last(to);
  ++index_;
  return leg;
}

}  // namespace topocover
