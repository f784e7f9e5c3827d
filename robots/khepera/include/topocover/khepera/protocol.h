// The Khepera's serial protocol (K-Team's ASCII protocol, reference section 6) as
// pure functions: commands are one upper-case letter and comma-separated integers
// ended by a carriage return; replies start with the same letter in lower case,
// then comma-separated values, ended by CR LF. Anything malformed is an Error,
// never a crash.
#pragma once

#include "topocover/core/error.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace topocover::khepera {

// The largest |target| of a C (set position) command, in pulses.
inline constexpr std::int64_t kMaxPositionTarget = (std::int64_t{1} << 23) - 2;
// The largest |speed| of a D command, in pulses per 10 ms.
inline constexpr int kMaxSpeed = 127;

// Commands, each ended by "\r".
std::string FormatVersion();                                                   // B
Result<std::string> FormatSetPosition(std::int64_t left, std::int64_t right);  // C,l,r
Result<std::string> FormatSetSpeed(int left, int right);                       // D,l,r
std::string FormatReadSpeed();                                                 // E
std::string FormatSetCounters(std::int32_t left, std::int32_t right);          // G,l,r
std::string FormatReadPosition();                                              // H
Result<std::string> FormatSetProfile(int max_speed_left, int acc_left,
                                     int max_speed_right,
                                     int acc_right);  // J,...
std::string FormatReadStatus();                       // K
Result<std::string> FormatLed(int led, int action);  // L,n,action (0 off, 1 on, 2 toggle)
std::string FormatReadSensors();                     // N

// One reply line: its letter (lower case) and its comma-separated fields. `line`
// may end with CR, LF or CR LF. `expected` is the command's letter (upper case).
struct Reply {
  char letter = 0;
  std::vector<std::string> fields;
};
Result<Reply> ParseReply(std::string_view line, char expected);

// Typed replies.
Status ParseAck(std::string_view line, char expected);  // c, d, g, j, l
struct WheelPair {
  std::int64_t left = 0, right = 0;
};
Result<WheelPair> ParseSpeed(std::string_view line);     // e,l,r
Result<WheelPair> ParsePosition(std::string_view line);  // h,l,r (32-bit counters)
Result<std::array<int, 8>> ParseSensors(std::string_view line);  // n,s0..s7 in 0..1023
Result<std::array<int, 6>> ParseStatus(std::string_view line);   // k, six values
struct Version {
  std::string bios, protocol;
};
Result<Version> ParseVersion(std::string_view line);  // b,5.02,5.01

// The robot's side, for the emulator: a command line parsed.
struct Command {
  char letter = 0;  // upper case
  std::vector<std::int64_t> args;
};
Result<Command> ParseCommand(std::string_view line);

}  // namespace topocover::khepera
