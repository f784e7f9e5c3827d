// Replies from a Khepera (and commands to the emulator), one line each.
#include "topocover/khepera/protocol.h"

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace topocover::khepera;
  const std::string line = topocover::fuzz::Text(data, size);
  static_cast<void>(ParseReply(line, line.empty() ? 'n' : line[0]));
  static_cast<void>(ParseAck(line, 'd'));
  static_cast<void>(ParseSpeed(line));
  static_cast<void>(ParsePosition(line));
  static_cast<void>(ParseSensors(line));
  static_cast<void>(ParseStatus(line));
  static_cast<void>(ParseVersion(line));
  static_cast<void>(ParseCommand(line));
  return 0;
}
