#include "coverage_map.h"

#include <algorithm>
#include <cstdlib>

namespace topocover {

NodeId CoverageMap::NodeAtOrNew(CellIndex cell, NodeKind kind) {
  if (auto it = node_at_.find({cell.i, cell.j});
      it != node_at_.end() && map_.HasNode(it->second)) {
    const NodeData& n = map_.node(it->second);
    if ((n.kind == NodeKind::kUncovered || n.kind == NodeKind::kFree) && kind != n.kind) {
      SetKind(it->second, kind);
    }
    return it->second;
  }
  NodeData data;
  data.kind = kind;
  data.cell = cell;
  data.position = {static_cast<double>(cell.i), static_cast<double>(cell.j)};
  const NodeId id = map_.AddNode(std::move(data));
  events_.push_back(
      {*step_, MapEvent::Op::kAddNode, map_.node(id).tag, 0, kind, EdgeKind::kOpen});
  node_at_[{cell.i, cell.j}] = id;
  if (kind == NodeKind::kUncovered) ++uncovered_;
  return id;
}

void CoverageMap::Connect(NodeId a, NodeId b, EdgeKind kind) {
  if (a == b || map_.FindEdge(a, b)) return;
  const CellIndex ca = map_.node(a).cell, cb = map_.node(b).cell;
  EdgeData e;
  e.kind = kind;
  // The length estimate: strips and strip steps between the ends (their city-block
  // distance), a lower bound of the route the travel state will drive.
  e.length = static_cast<double>(std::abs(ca.i - cb.i) + std::abs(ca.j - cb.j));
  e.behaviour = (kind == EdgeKind::kNorth || kind == EdgeKind::kSouth)
                    ? Behaviour::kWallFollow
                    : Behaviour::kForward;
  if (map_.AddEdge(a, b, std::move(e))) {
    events_.push_back({*step_, MapEvent::Op::kAddEdge, map_.node(a).tag, map_.node(b).tag,
                       NodeKind::kObstacle, kind});
  }
}

void CoverageMap::RemoveEdge(NodeId a, NodeId b) {
  const std::optional<EdgeId> e = map_.FindEdge(a, b);
  if (!e) return;
  events_.push_back({*step_, MapEvent::Op::kRemoveEdge, map_.node(a).tag,
                     map_.node(b).tag, NodeKind::kObstacle, map_.edge(*e).kind});
  map_.RemoveEdge(*e);
}

void CoverageMap::SetKind(NodeId id, NodeKind kind) {
  NodeData& n = map_.node(id);
  if (n.kind == kind) return;
  if (n.kind == NodeKind::kUncovered) --uncovered_;
  if (kind == NodeKind::kUncovered) ++uncovered_;
  n.kind = kind;
  events_.push_back({*step_, MapEvent::Op::kSetKind, n.tag, 0, kind, EdgeKind::kOpen});
}

void CoverageMap::OnVisit(CellIndex cell) {
  // A landmark made there later turns it into an obstacle or joint node.
  if (const auto it = node_at_.find({cell.i, cell.j}); it != node_at_.end()) {
    if (map_.node(it->second).kind == NodeKind::kUncovered)
      SetKind(it->second, NodeKind::kFree);
  }
}

void CoverageMap::RegisterUncovered(const CellRun& run, const CellRun& strip, int u) {
  for (int row = run.lo; row <= run.hi; ++row) {
    const auto it = node_at_.find({row, run.column});
    if (it != node_at_.end() && map_.HasNode(it->second) &&
        map_.node(it->second).kind == NodeKind::kUncovered) {
      return;  // this region is already on the map
    }
  }
  const int lo = std::max(strip.lo, run.lo), hi = std::min(strip.hi, run.hi);
  // The joint stands on the strip beside the run, or at the strip's end nearest a
  // run that continues the strip's own column.
  const int u_joint =
      lo <= hi ? std::clamp(u, lo, hi) : (run.lo > strip.hi ? strip.hi : strip.lo);
  const NodeId joint = NodeAtOrNew({u_joint, strip.column}, NodeKind::kJoint);
  Connect(
      last_, joint,
      map_.node(last_).cell.j == strip.column ? EdgeKind::kVertical : EdgeKind::kOpen);
  const NodeId a = NodeAtOrNew({run.lo, run.column}, NodeKind::kUncovered);
  const NodeId b = NodeAtOrNew({run.hi, run.column}, NodeKind::kUncovered);
  Connect(a, b, EdgeKind::kVertical);
  Connect(joint, a, EdgeKind::kOpen);
  Connect(joint, b, EdgeKind::kOpen);
}

void CoverageMap::OpenCell(const CellRun& strip, int u, CellRecord& cell) {
  const NodeId lo = NodeAtOrNew({strip.lo, strip.column}, NodeKind::kObstacle);
  const NodeId hi = NodeAtOrNew({strip.hi, strip.column}, NodeKind::kObstacle);
  Connect(lo, hi, EdgeKind::kVertical);
  const CellIndex last = map_.node(last_).cell;
  const int to_lo = std::abs(last.i - strip.lo) + std::abs(last.j - strip.column);
  const int to_hi = std::abs(last.i - strip.hi) + std::abs(last.j - strip.column);
  Connect(last_, to_lo <= to_hi ? lo : hi,
          last.j == strip.column ? EdgeKind::kVertical : EdgeKind::kOpen);
  cell.first_lo = lo;
  cell.first_hi = hi;
  map_.node(lo).bounds_cell = map_.node(hi).bounds_cell = cell.id;
  last_ = u == strip.lo ? lo : hi;
}

void CoverageMap::CloseCell(const CellRun& strip, int u, const CellRecord* cell) {
  const NodeId lo = NodeAtOrNew({strip.lo, strip.column}, NodeKind::kObstacle);
  const NodeId hi = NodeAtOrNew({strip.hi, strip.column}, NodeKind::kObstacle);
  Connect(lo, hi, EdgeKind::kVertical);
  if (cell) {
    Connect(cell->first_lo, lo, EdgeKind::kSouth);
    Connect(cell->first_hi, hi, EdgeKind::kNorth);
    map_.node(lo).bounds_cell = map_.node(hi).bounds_cell = cell->id;
  }
  const NodeId here = u == strip.lo ? lo : hi;
  Connect(last_, here, EdgeKind::kVertical);
  last_ = here;
}

}  // namespace topocover
