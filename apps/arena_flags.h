// --arena, --wall-mm, --arc-tolerance-mm: the arena's floor as exact regions, shared
// by `topocover metrics` and `topocover evaluate`.
#pragma once

#include "topocover/core/error.h"
#include "topocover/environment/environment_format.h"
#include "topocover/evaluation/arena_floor.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace topocover::cli {

struct ArenaFlags {
  std::string file;
  std::optional<double> wall_mm;  // replaces the file's `wall` thickness
  double arc_tolerance_mm = FloorGeometryOptions{}.arc_tolerance_mm;
};

inline void AddArenaFlags(
    CLI::App* cmd, ArenaFlags* f, bool required = true,
    const std::string& arena_help = "Arena environment (units mm, origin X Y)") {
  cmd->add_option("--arena", f->file, arena_help)->required(required);
  cmd->add_option("--wall-mm", f->wall_mm,
                  "Thickness of the arena's lines, centred on them (default: the file's "
                  "'wall' statement, else 0: a line is a wall's surface)")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--arc-tolerance-mm", f->arc_tolerance_mm,
                  "Largest gap between a circle and the chords standing for it")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1.0));
}

inline Result<ArenaFloor> ArenaFloorFrom(const ArenaFlags& f, double robot_diameter_mm) {
  Result<Environment> env = LoadEnvironmentFile(f.file);
  if (!env) return env.error();
  Result<Arena> arena = ArenaFromEnvironment(*env, f.wall_mm);
  if (!arena) return arena.error();
  FloorGeometryOptions o;
  o.arc_tolerance_mm = f.arc_tolerance_mm;
  Result<ArenaFloor> floor = BuildArenaFloor(*arena, robot_diameter_mm, o);
  if (!floor) return Error{floor.error().message, f.file};
  return floor;
}

}  // namespace topocover::cli
