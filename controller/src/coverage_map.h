// Map building for the topological controller (the source thesis, section 4.3):
// the nodes at the landmarks and ends of the decomposition's cells and at
// uncovered regions, the edges between them, and the record of every change.
#pragma once

#include "topocover/controller/coverage_log.h"
#include "topocover/controller/landmark_detection.h"
#include "topocover/controller/topological_map.h"

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace topocover {

// The decomposition cell being covered.
struct CellRecord {
  int id = 0;
  int sweep = -1;  // the side (+1 +v, -1 -v) its strips advance towards
  NodeId first_lo = 0, first_hi = 0;  // the ends of its first strip on the map
};

class CoverageMap {
 public:
  // Every change is stamped with `*step` (the motion commands issued so far).
  explicit CoverageMap(const long long* step) : step_(step) {}

  const TopologicalMap& map() const { return map_; }
  const std::vector<MapEvent>& events() const { return events_; }
  // Nodes of kind uncovered on the map.
  long uncovered() const { return uncovered_; }
  // The node the robot passed last.
  NodeId last() const { return last_; }
  void set_last(NodeId node) { last_ = node; }

  const NodeData& node(NodeId id) const { return map_.node(id); }
  // The node standing at `cell`, if any.
  std::optional<NodeId> NodeAt(CellIndex cell) const {
    const auto it = node_at_.find({cell.i, cell.j});
    if (it == node_at_.end() || !map_.HasNode(it->second)) return std::nullopt;
    return it->second;
  }
  // The node at `cell`, made of `kind` if there is none; a landmark found where an
  // uncovered or free node stood takes its place.
  NodeId NodeAtOrNew(CellIndex cell, NodeKind kind);
  void Connect(NodeId a, NodeId b, EdgeKind kind);
  void RemoveEdge(NodeId a, NodeId b);
  void SetKind(NodeId node, NodeKind kind);
  // The robot stood on `cell`: an uncovered node there is free space now.
  void OnVisit(CellIndex cell);
  // A region beside the strip the robot stands on (at row `u`) left for later: its
  // ends as uncovered nodes, joined to the strip.
  void RegisterUncovered(const CellRun& run, const CellRun& strip, int u);
  // The first strip of `cell` explored (the robot at row `u`): its ends are the
  // cell's first obstacle nodes.
  void OpenCell(const CellRun& strip, int u, CellRecord& cell);
  // The last strip of the cell (if any) done: its ends close it.
  void CloseCell(const CellRun& strip, int u, const CellRecord* cell);

  // Shortest map path from `from` to the nearest node of `kind` that `usable` accepts.
  template <typename Usable>
  std::vector<NodeId> PathToNearest(NodeId from, NodeKind kind, Usable usable) const {
    return map_.PathToNearest(from, kind, usable);
  }

 private:
  const long long* step_;
  TopologicalMap map_;
  std::map<std::pair<int, int>, NodeId> node_at_;
  std::vector<MapEvent> events_;
  long uncovered_ = 0;
  NodeId last_ = 0;
};

}  // namespace topocover
