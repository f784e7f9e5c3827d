// The topological controller's states and behaviours (the source thesis, chapter
// 4), and the records it keeps of them and of its map: what a trace, a view and a
// report show.
#pragma once

#include "topocover/controller/topological_map.h"

#include <string>
#include <string_view>

namespace topocover {

enum class ControllerState { kBoundary, kNormal, kTravel, kDone };
enum class ControllerBehaviour {
  kForward,
  kNextStrip,
  kWallFollow,
  kTurnAround,
  kFaceDirection,
  kChoose,
  kNone,
};
std::string_view ToString(ControllerState state);
std::string_view ToString(ControllerBehaviour behaviour);

struct ControllerLogEntry {
  long long step = 0;  // motion commands issued before this change
  ControllerState state = ControllerState::kBoundary;
  ControllerBehaviour behaviour = ControllerBehaviour::kNone;
  std::string note;  // why (a landmark, a goal, ...); may be empty
};

// One change of the topological map, in order, so a viewer can replay its growth.
// Nodes are named by tag; nodes are never removed, edges may be.
struct MapEvent {
  enum class Op { kAddNode, kSetKind, kAddEdge, kRemoveEdge };
  long long step = 0;  // motion commands issued before the change
  Op op = Op::kAddNode;
  int tag = 0;        // the node (add node, set kind) or an edge's first end
  int other_tag = 0;  // an edge's second end
  NodeKind node_kind = NodeKind::kObstacle;  // add node, set kind: the new kind
  EdgeKind edge_kind = EdgeKind::kOpen;      // add or remove edge
};
std::string_view ToString(MapEvent::Op op);

}  // namespace topocover
