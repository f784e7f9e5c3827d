// The topological map of the source thesis (sections 3 and 6.3): a connected,
// bidirected graph of landmark nodes and the edges between them, kept as adjacency
// lists. Boost Graph Library inside (topological_map.cc); plain ids and value types
// outside. Nodes and edges carry their kind, a numeric tag, an estimated position or
// length, the behaviour that traverses an edge, and extra data of any type.
#pragma once

#include "topocover/core/geometry.h"

#include <any>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace topocover {

enum class NodeKind {
  kObstacle,   // a landmark: a strip end against an obstacle, a cell corner
  kJoint,      // connects a landmark found in the middle of a strip to the map
  kUncovered,  // one of a pair standing for a cell detected but not yet covered
  kFree,       // an uncovered node whose cell was covered from elsewhere
};

enum class EdgeKind {
  kOpen,      // free space on both sides
  kVertical,  // a side boundary of a cell, along the strips
  kNorth,  // along an obstacle that lies above the edge (larger along-strip coordinate)
  kSouth,  // along an obstacle that lies below the edge
};

enum class Behaviour { kForward, kWallFollow };

std::string_view ToString(NodeKind kind);
std::string_view ToString(EdgeKind kind);
std::string_view ToString(Behaviour behaviour);

using NodeId = std::size_t;
using EdgeId = std::size_t;

struct NodeData {
  NodeKind kind = NodeKind::kObstacle;
  int tag = 0;           // unique, increasing in creation order
  Point2d position;      // estimated from odometry, in map cells (start frame)
  CellIndex cell;        // the map cell it stands in
  int bounds_cell = -1;  // the decomposition cell it bounds (-1: none yet)
  std::any extra;        // anything else a user attaches
};

struct EdgeData {
  EdgeKind kind = EdgeKind::kOpen;
  double length = 0.0;  // in map cells (strip steps)
  Behaviour behaviour = Behaviour::kForward;
  std::any extra;
};

struct MapEdgeView {
  EdgeId id;
  NodeId source, target;
  const EdgeData* data;
};

class TopologicalMap {
 public:
  TopologicalMap();
  ~TopologicalMap();
  TopologicalMap(TopologicalMap&&) noexcept;
  TopologicalMap& operator=(TopologicalMap&&) noexcept;
  TopologicalMap(const TopologicalMap&) = delete;
  TopologicalMap& operator=(const TopologicalMap&) = delete;

  // Adds a node; its tag is assigned here (the next integer).
  NodeId AddNode(NodeData data);
  // Adds an undirected (bidirected) edge; returns nullopt if either node is gone.
  std::optional<EdgeId> AddEdge(NodeId a, NodeId b, EdgeData data);
  // Removes a node and every edge incident to it. Ids of other nodes stay valid.
  void RemoveNode(NodeId node);
  void RemoveEdge(EdgeId edge);

  bool HasNode(NodeId node) const;
  bool HasEdge(EdgeId edge) const;
  bool empty() const { return NodeCount() == 0; }
  std::size_t NodeCount() const;
  std::size_t EdgeCount() const;
  std::size_t Degree(NodeId node) const;

  NodeData& node(NodeId id);
  const NodeData& node(NodeId id) const;
  EdgeData& edge(EdgeId id);
  const EdgeData& edge(EdgeId id) const;

  std::vector<NodeId> Nodes() const;
  std::vector<MapEdgeView> Edges() const;
  std::vector<NodeId> AdjacentNodes(NodeId node) const;
  std::vector<MapEdgeView> IncidentEdges(NodeId node) const;
  // The edge between a and b, if there is one.
  std::optional<EdgeId> FindEdge(NodeId a, NodeId b) const;

  // Breadth-first search over edge lengths (Dijkstra) from `from` to the nearest
  // node of `kind` accepted by `accept`; returns the node path from `from` to it,
  // or empty when none is reachable.
  template <class Accept>
  std::vector<NodeId> PathToNearest(NodeId from, NodeKind kind, Accept accept) const {
    return PathToNearestImpl(from, kind, [&](NodeId n) { return accept(n); });
  }

 private:
  std::vector<NodeId> PathToNearestImpl(NodeId from, NodeKind kind,
                                        const std::function<bool(NodeId)>& accept) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace topocover
