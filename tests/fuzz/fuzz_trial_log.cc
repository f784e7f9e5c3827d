// Trial logs (JSON lines from topocover khepera --log).
#include "topocover/khepera/trial_log.h"

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static_cast<void>(
      topocover::khepera::ReadTrialLog(topocover::fuzz::AsFile(data, size, ".jsonl")));
  return 0;
}
