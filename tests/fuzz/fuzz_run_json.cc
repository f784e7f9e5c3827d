// run.json, as topocover view reads it.
#include "fuzz_input.h"
#include "run_record.h"
#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json doc =
      nlohmann::json::parse(topocover::fuzz::Text(data, size), nullptr, false);
  if (!doc.is_discarded())
    static_cast<void>(topocover::cli::RunRecordFromJson(doc, "fuzz.json"));
  return 0;
}
