#include "topocover/controller/topological_map.h"

#include <boost/graph/adjacency_list.hpp>

#include <cassert>
#include <limits>
#include <queue>
#include <unordered_map>

namespace topocover {

std::string_view ToString(NodeKind kind) {
  switch (kind) {
    case NodeKind::kObstacle:
      return "obstacle";
    case NodeKind::kJoint:
      return "joint";
    case NodeKind::kUncovered:
      return "uncovered";
    case NodeKind::kFree:
      return "free";
  }
  return "?";
}

std::string_view ToString(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::kOpen:
      return "open";
    case EdgeKind::kVertical:
      return "vertical";
    case EdgeKind::kNorth:
      return "north";
    case EdgeKind::kSouth:
      return "south";
  }
  return "?";
}

std::string_view ToString(Behaviour behaviour) {
  switch (behaviour) {
    case Behaviour::kForward:
      return "forward";
    case Behaviour::kWallFollow:
      return "wall follow";
  }
  return "?";
}

// A bidirectional adjacency list: each map edge is one arc, traversable both ways,
// found from either end through out- and in-edges. listS for vertices and edges:
// descriptors stay valid when others are removed, so plain ids map to descriptors
// through two tables.
struct TopologicalMap::Impl {
  struct VertexProps {
    NodeId id;
    NodeData data;
  };
  struct EdgeProps {
    EdgeId id;
    EdgeData data;
  };
  using Graph = boost::adjacency_list<boost::listS, boost::listS, boost::bidirectionalS,
                                      VertexProps, EdgeProps>;
  using Vertex = Graph::vertex_descriptor;
  using Edge = Graph::edge_descriptor;

  Graph graph;
  std::unordered_map<NodeId, Vertex> vertices;
  std::unordered_map<EdgeId, Edge> edges;
  NodeId next_node = 0;
  // Search scratch (PathToNearest), indexed by node id.
  std::vector<double> dist;
  std::vector<NodeId> parent;
  std::vector<std::uint32_t> stamp;
  std::uint32_t generation = 0;
  EdgeId next_edge = 0;
  int next_tag = 0;

  Vertex V(NodeId id) const {
    auto it = vertices.find(id);
    assert(it != vertices.end());
    return it->second;
  }
  Edge E(EdgeId id) const {
    auto it = edges.find(id);
    assert(it != edges.end());
    return it->second;
  }
  MapEdgeView View(const Edge& e) const {
    return {graph[e].id, graph[boost::source(e, graph)].id,
            graph[boost::target(e, graph)].id, &graph[e].data};
  }
};

TopologicalMap::TopologicalMap() : impl_(std::make_unique<Impl>()) {}
TopologicalMap::~TopologicalMap() = default;
TopologicalMap::TopologicalMap(TopologicalMap&&) noexcept = default;
TopologicalMap& TopologicalMap::operator=(TopologicalMap&&) noexcept = default;

NodeId TopologicalMap::AddNode(NodeData data) {
  const NodeId id = impl_->next_node++;
  data.tag = impl_->next_tag++;
  const Impl::Vertex v =
      boost::add_vertex(Impl::VertexProps{id, std::move(data)}, impl_->graph);
  impl_->vertices.emplace(id, v);
  return id;
}

std::optional<EdgeId> TopologicalMap::AddEdge(NodeId a, NodeId b, EdgeData data) {
  if (!HasNode(a) || !HasNode(b)) return std::nullopt;
  const EdgeId id = impl_->next_edge++;
  auto [e, added] = boost::add_edge(impl_->V(a), impl_->V(b),
                                    Impl::EdgeProps{id, std::move(data)}, impl_->graph);
  assert(added);
  (void)added;
  impl_->edges.emplace(id, e);
  return id;
}

void TopologicalMap::RemoveNode(NodeId node) {
  if (!HasNode(node)) return;
  const Impl::Vertex v = impl_->V(node);
  for (const MapEdgeView& e : IncidentEdges(node)) impl_->edges.erase(e.id);
  boost::clear_vertex(v, impl_->graph);
  boost::remove_vertex(v, impl_->graph);
  impl_->vertices.erase(node);
}

void TopologicalMap::RemoveEdge(EdgeId edge) {
  if (!HasEdge(edge)) return;
  boost::remove_edge(impl_->E(edge), impl_->graph);
  impl_->edges.erase(edge);
}

bool TopologicalMap::HasNode(NodeId node) const {
  return impl_->vertices.count(node) != 0;
}
bool TopologicalMap::HasEdge(EdgeId edge) const { return impl_->edges.count(edge) != 0; }
std::size_t TopologicalMap::NodeCount() const {
  return boost::num_vertices(impl_->graph);
}
std::size_t TopologicalMap::EdgeCount() const { return boost::num_edges(impl_->graph); }
std::size_t TopologicalMap::Degree(NodeId node) const {
  return boost::out_degree(impl_->V(node), impl_->graph) +
         boost::in_degree(impl_->V(node), impl_->graph);
}

NodeData& TopologicalMap::node(NodeId id) { return impl_->graph[impl_->V(id)].data; }
const NodeData& TopologicalMap::node(NodeId id) const {
  return impl_->graph[impl_->V(id)].data;
}
EdgeData& TopologicalMap::edge(EdgeId id) { return impl_->graph[impl_->E(id)].data; }
const EdgeData& TopologicalMap::edge(EdgeId id) const {
  return impl_->graph[impl_->E(id)].data;
}

std::vector<NodeId> TopologicalMap::Nodes() const {
  std::vector<NodeId> ids;
  for (auto [it, end] = boost::vertices(impl_->graph); it != end; ++it) {
    ids.push_back(impl_->graph[*it].id);
  }
  return ids;
}

std::vector<MapEdgeView> TopologicalMap::Edges() const {
  std::vector<MapEdgeView> out;
  for (auto [it, end] = boost::edges(impl_->graph); it != end; ++it)
    out.push_back(impl_->View(*it));
  return out;
}

std::vector<NodeId> TopologicalMap::AdjacentNodes(NodeId node) const {
  std::vector<NodeId> out;
  for (const MapEdgeView& e : IncidentEdges(node)) out.push_back(e.target);
  return out;
}

std::vector<MapEdgeView> TopologicalMap::IncidentEdges(NodeId node) const {
  std::vector<MapEdgeView> out;
  const Impl::Vertex v = impl_->V(node);
  for (auto [it, end] = boost::out_edges(v, impl_->graph); it != end; ++it) {
    out.push_back(impl_->View(*it));
  }
  for (auto [it, end] = boost::in_edges(v, impl_->graph); it != end; ++it) {
    MapEdgeView view = impl_->View(*it);
    std::swap(view.source, view.target);  // as seen from `node`
    out.push_back(view);
  }
  return out;
}

std::optional<EdgeId> TopologicalMap::FindEdge(NodeId a, NodeId b) const {
  if (!HasNode(a) || !HasNode(b)) return std::nullopt;
  if (auto [e, found] = boost::edge(impl_->V(a), impl_->V(b), impl_->graph); found) {
    return impl_->graph[e].id;
  }
  if (auto [e, found] = boost::edge(impl_->V(b), impl_->V(a), impl_->graph); found) {
    return impl_->graph[e].id;
  }
  return std::nullopt;
}

std::vector<NodeId> TopologicalMap::PathToNearestImpl(
    NodeId from, NodeKind kind, const std::function<bool(NodeId)>& accept) const {
  if (!HasNode(from)) return {};
  // A uniform-cost search that stops at the first accepted node settled: the
  // nearest by summed edge length, expanding outward from `from` like a BFS. Node
  // ids are dense (never reused), so plain vectors index them.
  const std::size_t n = impl_->next_node;
  // Scratch reused between searches; a stamp per entry says which search set it.
  std::vector<double>& dist = impl_->dist;
  std::vector<NodeId>& parent = impl_->parent;
  std::vector<std::uint32_t>& stamp = impl_->stamp;
  if (dist.size() < n) {
    dist.resize(n);
    parent.resize(n);
    stamp.resize(n, 0);
  }
  const std::uint32_t gen = ++impl_->generation;
  auto d_of = [&](NodeId v) {
    return stamp[v] == gen ? dist[v] : std::numeric_limits<double>::infinity();
  };
  using Item = std::pair<double, NodeId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[from] = 0.0;
  stamp[from] = gen;
  open.push({0.0, from});
  const Impl::Graph& g = impl_->graph;
  auto relax = [&](NodeId u, double d, Impl::Vertex other, const EdgeData& e) {
    const NodeId v = g[other].id;
    const double nd = d + e.length;
    if (nd < d_of(v)) {
      dist[v] = nd;
      stamp[v] = gen;
      parent[v] = u;
      open.push({nd, v});
    }
  };
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > d_of(u)) continue;
    const Impl::Vertex vu = impl_->V(u);
    if (u != from && g[vu].data.kind == kind && accept(u)) {
      std::vector<NodeId> path{u};
      for (NodeId p = u; p != from;) path.push_back(p = parent[p]);
      return {path.rbegin(), path.rend()};
    }
    for (auto [it, end] = boost::out_edges(vu, g); it != end; ++it) {
      relax(u, d, boost::target(*it, g), g[*it].data);
    }
    for (auto [it, end] = boost::in_edges(vu, g); it != end; ++it) {
      relax(u, d, boost::source(*it, g), g[*it].data);
    }
  }
  return {};
}

}  // namespace topocover
