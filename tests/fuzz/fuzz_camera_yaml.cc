// floor.yml and camera.yml (OpenCV YAML).
#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/floor.h"

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = topocover::fuzz::AsFile(data, size, ".yml");
  topocover::Result<topocover::FloorCalibration> floor = topocover::ReadFloorYaml(path);
  if (floor) {
    // A floor read is one the mapping can use.
    static_cast<void>(
        topocover::ImageToFloor(*floor, {floor->camera.cx, floor->camera.cy}));
  }
  static_cast<void>(topocover::ReadCameraYaml(path));
  return 0;
}
