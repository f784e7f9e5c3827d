// Environment files (the text format of docs/environment-format.md), and the arena
// made of them.
#include "topocover/environment/arena.h"
#include "topocover/environment/environment_format.h"

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace topocover;
  Result<Environment> env = ParseEnvironment(fuzz::Text(data, size), "fuzz.env");
  if (env && env->unit == LengthUnit::kMillimetres) {
    Result<Arena> arena = ArenaFromEnvironment(*env);
    static_cast<void>(arena);
  }
  return 0;
}
