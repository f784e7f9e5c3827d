// Image sequences tracked (`track` on a path with '*'): the input is up to eight
// frames' image files, separated by "\n%%frame\n", written as frame_0.pgm, frame_1.pgm,
// ... and tracked with the background taken from the frames themselves.
#include "topocover/vision/track_video.h"

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> frames =
      topocover::fuzz::Parts(data, size, "\n%%frame\n", 8);
  const std::filesystem::path dir = topocover::fuzz::FreshFolder();
  for (std::size_t k = 0; k < frames.size(); ++k)
    topocover::fuzz::WriteBytes(dir / ("frame_" + std::to_string(k) + ".pgm"), frames[k]);
  topocover::TrackVideoOptions options;
  options.tracker.radius_px = 10.0;
  options.background_samples = 3;
  static_cast<void>(
      topocover::TrackVideo((dir / "frame_*.pgm").string(), nullptr, options));
  return 0;
}
