#include "topocover/gridworld/world_source.h"

#include "topocover/environment/default_environment.h"
#include "topocover/environment/environment_format.h"
#include "topocover/gridworld/occupancy_image.h"

#include <cmath>
#include <filesystem>

namespace topocover {

bool WorldSource::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if ((!env_file.empty()) + (!env_text.empty()) + (!map_file.empty()) > 1)
    return fail("give one environment file, environment text or occupancy map");
  if (!(resolution_m > 0) || !std::isfinite(resolution_m))
    return fail("the map's resolution must be a positive number of metres per pixel");
  if (!(cell_size_m > 0) || !std::isfinite(cell_size_m))
    return fail("the cell size must be a positive number of metres");
  return true;
}

Result<WorldMap> LoadWorldMap(const WorldSource& source, std::string* name) {
  if (std::string why; !source.IsValid(&why)) return Error{why, ""};
  if (!source.map_file.empty()) {
    *name = source.map_file;
    const std::string ext = std::filesystem::path(source.map_file).extension().string();
    if (ext == ".yaml" || ext == ".yml")
      return LoadRosMapYaml(source.map_file, source.cell_size_m);
    OccupancyImageOptions o;
    o.resolution_m = source.resolution_m;
    o.cell_size_m = source.cell_size_m;
    return LoadOccupancyImage(source.map_file, o);
  }
  Result<Environment> env =
      !source.env_file.empty()   ? LoadEnvironmentFile(source.env_file)
      : !source.env_text.empty() ? ParseEnvironment(source.env_text, source.env_text_name)
                                 : ParseEnvironment(DefaultEnvironmentText(),
                                                    std::string(kDefaultEnvironmentName));
  if (!env) return env.error();
  *name = env->source;
  RasterOptions r;
  r.cell_size_mm = source.cell_size_m * 1000.0;
  return Rasterize(*env, r);
}

}  // namespace topocover
