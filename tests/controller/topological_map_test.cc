#include "topocover/controller/topological_map.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace topocover {
namespace {

NodeData Node(NodeKind kind, double x, double y) {
  NodeData n;
  n.kind = kind;
  n.position = {x, y};
  n.cell = {static_cast<int>(x), static_cast<int>(y)};
  return n;
}

EdgeData Edge(EdgeKind kind, double length) {
  EdgeData e;
  e.kind = kind;
  e.length = length;
  return e;
}

TEST(TopologicalMap, StartsEmpty) {
  TopologicalMap map;
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(map.NodeCount(), 0u);
  EXPECT_EQ(map.EdgeCount(), 0u);
}

TEST(TopologicalMap, NodesGetIncreasingTagsAndKeepTheirData) {
  TopologicalMap map;
  const NodeId a = map.AddNode(Node(NodeKind::kObstacle, 1, 2));
  const NodeId b = map.AddNode(Node(NodeKind::kUncovered, 3, 4));
  EXPECT_EQ(map.node(a).tag, 0);
  EXPECT_EQ(map.node(b).tag, 1);
  EXPECT_EQ(map.node(b).kind, NodeKind::kUncovered);
  EXPECT_EQ(map.node(a).position, (Point2d{1, 2}));
  EXPECT_FALSE(map.empty());
}

TEST(TopologicalMap, EdgesAreBidirected) {
  TopologicalMap map;
  const NodeId a = map.AddNode(Node(NodeKind::kObstacle, 0, 0));
  const NodeId b = map.AddNode(Node(NodeKind::kObstacle, 0, 5));
  const NodeId c = map.AddNode(Node(NodeKind::kJoint, 3, 0));
  ASSERT_TRUE(map.AddEdge(a, b, Edge(EdgeKind::kVertical, 5)));
  ASSERT_TRUE(map.AddEdge(c, a, Edge(EdgeKind::kSouth, 3)));
  EXPECT_EQ(map.EdgeCount(), 2u);
  EXPECT_EQ(map.Degree(a), 2u);
  EXPECT_EQ(map.Degree(b), 1u);
  auto adj = map.AdjacentNodes(a);
  std::sort(adj.begin(), adj.end());
  EXPECT_EQ(adj, (std::vector<NodeId>{b, c}));
  EXPECT_EQ(map.AdjacentNodes(b), std::vector<NodeId>{a});
  ASSERT_TRUE(map.FindEdge(b, a));
  EXPECT_EQ(map.edge(*map.FindEdge(b, a)).kind, EdgeKind::kVertical);
  // Incident edges are reported from the asking node's side.
  for (const MapEdgeView& e : map.IncidentEdges(a)) EXPECT_EQ(e.source, a);
  EXPECT_FALSE(map.FindEdge(b, c));
}

TEST(TopologicalMap, RemovingANodeRemovesItsEdgesAndKeepsOtherIds) {
  TopologicalMap map;
  const NodeId a = map.AddNode(Node(NodeKind::kObstacle, 0, 0));
  const NodeId b = map.AddNode(Node(NodeKind::kObstacle, 0, 5));
  const NodeId c = map.AddNode(Node(NodeKind::kObstacle, 5, 5));
  map.AddEdge(a, b, Edge(EdgeKind::kVertical, 5));
  map.AddEdge(b, c, Edge(EdgeKind::kNorth, 5));
  map.RemoveNode(b);
  EXPECT_FALSE(map.HasNode(b));
  EXPECT_EQ(map.NodeCount(), 2u);
  EXPECT_EQ(map.EdgeCount(), 0u);
  EXPECT_EQ(map.node(c).position, (Point2d{5, 5}));
  EXPECT_FALSE(map.AddEdge(a, b, Edge(EdgeKind::kOpen, 1)).has_value());
  const EdgeId e = *map.AddEdge(a, c, Edge(EdgeKind::kOpen, 7));
  map.RemoveEdge(e);
  EXPECT_EQ(map.Degree(a), 0u);
}

TEST(TopologicalMap, ExtraDataOfAnyType) {
  TopologicalMap map;
  NodeData n = Node(NodeKind::kObstacle, 0, 0);
  n.extra = std::string("sonar signature");
  const NodeId a = map.AddNode(std::move(n));
  const NodeId b = map.AddNode(Node(NodeKind::kObstacle, 1, 0));
  EdgeData e = Edge(EdgeKind::kOpen, 1);
  e.extra = 42;
  const EdgeId id = *map.AddEdge(a, b, std::move(e));
  EXPECT_EQ(std::any_cast<std::string>(map.node(a).extra), "sonar signature");
  EXPECT_EQ(std::any_cast<int>(map.edge(id).extra), 42);
}

TEST(TopologicalMap, PathToNearestGoesByLengthNotHops) {
  //   a --1-- b --1-- u1 (uncovered)
  //   a --------0.5-------- c --0.5-- u2 (uncovered)
  TopologicalMap map;
  const NodeId a = map.AddNode(Node(NodeKind::kObstacle, 0, 0));
  const NodeId b = map.AddNode(Node(NodeKind::kObstacle, 1, 0));
  const NodeId u1 = map.AddNode(Node(NodeKind::kUncovered, 2, 0));
  const NodeId c = map.AddNode(Node(NodeKind::kJoint, 0, 1));
  const NodeId u2 = map.AddNode(Node(NodeKind::kUncovered, 0, 2));
  map.AddEdge(a, b, Edge(EdgeKind::kOpen, 1));
  map.AddEdge(b, u1, Edge(EdgeKind::kOpen, 1));
  map.AddEdge(a, c, Edge(EdgeKind::kOpen, 0.5));
  map.AddEdge(c, u2, Edge(EdgeKind::kOpen, 0.5));
  EXPECT_EQ(map.PathToNearest(a, NodeKind::kUncovered, [](NodeId) { return true; }),
            (std::vector<NodeId>{a, c, u2}));
  // A filter can refuse a goal.
  EXPECT_EQ(map.PathToNearest(a, NodeKind::kUncovered, [&](NodeId n) { return n != u2; }),
            (std::vector<NodeId>{a, b, u1}));
  EXPECT_TRUE(map.PathToNearest(a, NodeKind::kFree, [](NodeId) { return true; }).empty());
}

}  // namespace
}  // namespace topocover
