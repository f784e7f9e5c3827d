// An arena (an environment in millimetres) as things on the floor: the outline, wall
// segments with their thickness, and discs, all in floor millimetres (the file's
// `origin` applied). The one conversion the emulator, the renderer and the
// evaluation use, so that they agree on where the floor ends.
//
// The convention (docs/environment-format.md, "Arenas"): the outline `size W H` is
// the inner surface of the arena's walls; a `line` is a wall's surface (zero
// thickness) unless `wall T` gives a thickness, then the wall is T thick, centred on
// the line and reaching T/2 past its ends; a `circle` is a solid disc.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"
#include "topocover/environment/environment.h"

#include <array>
#include <optional>
#include <vector>

namespace topocover {

struct ArenaWall {
  Point2d a_mm, b_mm;
  double thickness_mm = 0;  // centred on a-b
};

struct ArenaDisc {
  Point2d centre_mm;
  double radius_mm = 0;
};

struct Arena {
  Point2d min_mm, max_mm;  // the outline: the walls' inner surface
  std::vector<ArenaWall> walls;
  std::vector<ArenaDisc> discs;
  std::optional<Pose2d> start;  // floor mm, heading in radians

  // The outline as four zero-thickness walls, counter-clockwise from the south-west.
  std::array<ArenaWall, 4> Outline() const;
  // The segments bounding every obstacle: the outline, zero-thickness walls as they
  // are, thick walls as the four sides of their body (for a ray caster or a contact
  // model that knows only segments and discs).
  std::vector<ArenaWall> SurfaceSegments() const;
};

// Errors when the environment is not in millimetres. `wall_mm_override`, when set,
// replaces the file's `wall` thickness (a flag's value).
Result<Arena> ArenaFromEnvironment(const Environment& env,
                                   std::optional<double> wall_mm_override = {});

}  // namespace topocover
