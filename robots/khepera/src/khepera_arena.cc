#include "topocover/khepera/khepera_arena.h"

#include "topocover/environment/arena.h"

namespace topocover::khepera {

Result<KheperaArena> KheperaArenaFrom(const Environment& env) {
  Environment local = env;
  local.origin.reset();
  Result<Arena> arena = ArenaFromEnvironment(local);
  if (!arena) return Error{"a Khepera arena needs 'units mm'", env.source, 1};
  KheperaArena out;
  out.world = floorsim::FloorWorldFromArena(*arena);
  out.start = arena->start.value_or(Pose2d{60, 60, HeadingAngle(Heading::kNorth)});
  if (env.origin) out.origin_mm = *env.origin;
  return out;
}

}  // namespace topocover::khepera
