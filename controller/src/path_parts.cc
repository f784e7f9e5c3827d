#include "topocover/controller/path_parts.h"

#include <numeric>

namespace topocover {

std::string_view ToString(PathPart part) {
  switch (part) {
    case PathPart::kStrip:
      return "strips";
    case PathPart::kStripAgain:
      return "strips_again";
    case PathPart::kStripEnd:
      return "strip_ends";
    case PathPart::kSlideBack:
      return "slides_back";
    case PathPart::kNextStrip:
      return "next_strips";
    case PathPart::kJoin:
      return "joins";
    case PathPart::kBandPass:
      return "band_passes";
    case PathPart::kBypass:
      return "bypasses";
    case PathPart::kTravel:
      return "travel";
    case PathPart::kOther:
      return "other";
  }
  return "?";
}

PathPart PartOf(ControllerState state, ControllerBehaviour behaviour, MoveKind kind,
                bool revisit) {
  if (state == ControllerState::kTravel) return PathPart::kTravel;
  switch (kind) {
    case MoveKind::kCloseIn:
    case MoveKind::kBackToCellCentre:
      return PathPart::kStripEnd;
    case MoveKind::kJoinAlongWall:
      return PathPart::kJoin;
    case MoveKind::kShiftAcross:
    case MoveKind::kBandMove:
    case MoveKind::kBackToLine:
      return PathPart::kBandPass;
    case MoveKind::kBypass:
      return PathPart::kBypass;
    case MoveKind::kForward:
    case MoveKind::kFollowWall:
    case MoveKind::kTurnLeft:
    case MoveKind::kTurnRight:
      break;
  }
  switch (behaviour) {
    case ControllerBehaviour::kForward:
    case ControllerBehaviour::kTurnAround:
      return revisit ? PathPart::kStripAgain : PathPart::kStrip;
    case ControllerBehaviour::kWallFollow:
      return PathPart::kSlideBack;
    case ControllerBehaviour::kNextStrip:
      return PathPart::kNextStrip;
    default:
      return PathPart::kOther;
  }
}

double PathBreakdown::Total() const {
  return std::accumulate(length.begin(), length.end(), 0.0);
}

}  // namespace topocover
