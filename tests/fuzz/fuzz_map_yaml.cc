// ROS map_server YAML and the occupancy image it names. The input is the YAML, then
// optionally "\n%%image\n" and the image's bytes, written as map.pgm beside it (the
// seeds' YAML names that file); without an image part the YAML is read alone.
#include "topocover/gridworld/occupancy_image.h"

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts =
      topocover::fuzz::Parts(data, size, "\n%%image\n", 2);
  const std::filesystem::path dir = topocover::fuzz::FreshFolder();
  topocover::fuzz::WriteBytes(dir / "map.yaml", parts[0]);
  if (parts.size() > 1) {
    topocover::fuzz::WriteBytes(dir / "map.pgm", parts[1]);
    static_cast<void>(topocover::LoadOccupancyImage((dir / "map.pgm").string()));
  }
  static_cast<void>(topocover::LoadRosMapYaml((dir / "map.yaml").string()));
  return 0;
}
