#include "topocover/controller/coverage_log.h"

namespace topocover {

std::string_view ToString(ControllerState state) {
  switch (state) {
    case ControllerState::kBoundary:
      return "boundary";
    case ControllerState::kNormal:
      return "normal";
    case ControllerState::kTravel:
      return "travel";
    case ControllerState::kDone:
      return "done";
  }
  return "?";
}

std::string_view ToString(ControllerBehaviour behaviour) {
  switch (behaviour) {
    case ControllerBehaviour::kForward:
      return "forward";
    case ControllerBehaviour::kNextStrip:
      return "next strip";
    case ControllerBehaviour::kWallFollow:
      return "wall follow";
    case ControllerBehaviour::kTurnAround:
      return "turn around";
    case ControllerBehaviour::kFaceDirection:
      return "face direction";
    case ControllerBehaviour::kChoose:
      return "choose";
    case ControllerBehaviour::kNone:
      return "none";
  }
  return "?";
}

std::string_view ToString(MapEvent::Op op) {
  switch (op) {
    case MapEvent::Op::kAddNode:
      return "add node";
    case MapEvent::Op::kSetKind:
      return "set kind";
    case MapEvent::Op::kAddEdge:
      return "add edge";
    case MapEvent::Op::kRemoveEdge:
      return "remove edge";
  }
  return "?";
}

}  // namespace topocover
