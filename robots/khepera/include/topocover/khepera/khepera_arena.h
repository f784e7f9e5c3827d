// An environment file as the Khepera emulator's world: the arena in its own frame
// (the environment's origin shifts only the truth it writes), every obstacle surface
// as a segment (thick walls as their bodies' sides), and the discs.
#pragma once

#include "topocover/core/error.h"
#include "topocover/environment/environment.h"
#include "topocover/khepera/khepera_model.h"

namespace topocover::khepera {

struct KheperaArena {
  KheperaWorld world;
  Pose2d start;       // the file's `start`, else (60, 60) facing north
  Point2d origin_mm;  // the file's `origin`: where its (0, 0) lies on the floor
};

// Errors: an environment not in `units mm`.
Result<KheperaArena> KheperaArenaFrom(const Environment& env);

}  // namespace topocover::khepera
