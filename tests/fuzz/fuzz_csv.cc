// The CSV files read by column name: calibration points, truths, path.csv.
#include "topocover/calibration/floor.h"
#include "topocover/vision/renderer.h"
#include "topocover/vision/track_video.h"

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = topocover::fuzz::AsFile(data, size, ".csv");
  static_cast<void>(topocover::LoadFloorPoints(path));
  static_cast<void>(topocover::LoadTruthCsv(path));
  static_cast<void>(topocover::ReadPathCsv(path));
  return 0;
}
