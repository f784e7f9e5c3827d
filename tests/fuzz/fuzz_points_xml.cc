// Calibration points in XML (the overhead arena's calibrationPoints.xml, pugixml).
#include "topocover/calibration/floor.h"

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static_cast<void>(
      topocover::LoadFloorPoints(topocover::fuzz::AsFile(data, size, ".xml")));
  return 0;
}
