// Where a simulated run's world comes from: an environment file, an occupancy image
// (or a ROS map_server YAML), or the embedded 50 x 50 environment.
#pragma once

#include "topocover/core/error.h"
#include "topocover/gridworld/world_map.h"

#include <string>

namespace topocover {

struct WorldSource {
  std::string env_file;  // docs/environment-format.md
  // Or the environment's text itself, named `env_text_name` in errors and run.json.
  std::string env_text;
  std::string env_text_name = "environment";
  std::string map_file;  // PNG/PGM (free when >= 250) or ROS map_server YAML
  // Metres per pixel of map_file (a YAML names its own).
  double resolution_m = 0.05;
  // Metres per simulator cell, for map_file and for `units mm` environments.
  double cell_size_m = 0.055;

  bool IsValid(std::string* error) const;
};

// The world, rasterised; `name` is set to its source as run.json names it (the
// path, or "embedded:default"). Errors name the file and what is wrong in it.
Result<WorldMap> LoadWorldMap(const WorldSource& source, std::string* name);

}  // namespace topocover
