#include "topocover/khepera/protocol.h"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <optional>

namespace topocover::khepera {
namespace {

std::string_view Trim(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n'))
    line.remove_suffix(1);
  return line;
}

std::vector<std::string_view> Split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = s.find(',', start);
    out.push_back(s.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::optional<std::int64_t> Integer(std::string_view s) {
  std::int64_t v = 0;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

Error Bad(std::string_view line, const std::string& what) {
  std::string shown(Trim(line));
  if (shown.size() > 60) shown = shown.substr(0, 60) + "...";
  return Error{what + " (reply '" + shown + "')", "khepera"};
}

template <std::size_t N>
Result<std::array<std::int64_t, N>> Values(std::string_view line, char expected) {
  Result<Reply> r = ParseReply(line, expected);
  if (!r) return r.error();
  if (r->fields.size() != N) {
    return Bad(line, "expected " + std::to_string(N) + " values, got " +
                         std::to_string(r->fields.size()));
  }
  std::array<std::int64_t, N> out{};
  for (std::size_t k = 0; k < N; ++k) {
    const auto v = Integer(r->fields[k]);
    if (!v) return Bad(line, "value " + std::to_string(k + 1) + " is not an integer");
    out[k] = *v;
  }
  return out;
}

}  // namespace

std::string FormatVersion() { return "B\r"; }
std::string FormatReadSpeed() { return "E\r"; }
std::string FormatReadPosition() { return "H\r"; }
std::string FormatReadStatus() { return "K\r"; }
std::string FormatReadSensors() { return "N\r"; }

Result<std::string> FormatSetPosition(std::int64_t l, std::int64_t r) {
  if (l < -kMaxPositionTarget || l > kMaxPositionTarget || r < -kMaxPositionTarget ||
      r > kMaxPositionTarget) {
    return Error{"position target beyond +-(2^23 - 2) pulses", "khepera"};
  }
  return "C," + std::to_string(l) + "," + std::to_string(r) + "\r";
}

Result<std::string> FormatSetSpeed(int l, int r) {
  if (l < -kMaxSpeed || l > kMaxSpeed || r < -kMaxSpeed || r > kMaxSpeed) {
    return Error{"speed beyond +-127 pulses per 10 ms", "khepera"};
  }
  return "D," + std::to_string(l) + "," + std::to_string(r) + "\r";
}

std::string FormatSetCounters(std::int32_t l, std::int32_t r) {
  return "G," + std::to_string(l) + "," + std::to_string(r) + "\r";
}

Result<std::string> FormatSetProfile(int vl, int al, int vr, int ar) {
  for (int v : {vl, al, vr, ar}) {
    if (v < 0 || v > 255) return Error{"profile values must be 0..255", "khepera"};
  }
  return "J," + std::to_string(vl) + "," + std::to_string(al) + "," + std::to_string(vr) +
         "," + std::to_string(ar) + "\r";
}

Result<std::string> FormatLed(int led, int action) {
  if (led < 0 || led > 1 || action < 0 || action > 2) {
    return Error{"LED 0 or 1, action 0 (off), 1 (on) or 2 (toggle)", "khepera"};
  }
  return "L," + std::to_string(led) + "," + std::to_string(action) + "\r";
}

Result<Reply> ParseReply(std::string_view line, char expected) {
  const std::string_view s = Trim(line);
  const char want = static_cast<char>(std::tolower(static_cast<unsigned char>(expected)));
  if (s.empty()) return Bad(line, "empty reply");
  if (s[0] != want)
    return Bad(line, std::string("expected a reply starting with '") + want + "'");
  Reply r;
  r.letter = s[0];
  if (s.size() == 1) return r;
  if (s[1] != ',') return Bad(line, "expected ',' after the reply letter");
  for (std::string_view f : Split(s.substr(2))) r.fields.emplace_back(f);
  return r;
}

Status ParseAck(std::string_view line, char expected) {
  Result<Reply> r = ParseReply(line, expected);
  if (!r) return r.error();
  return OkStatus();
}

Result<WheelPair> ParseSpeed(std::string_view line) {
  Result<std::array<std::int64_t, 2>> v = Values<2>(line, 'E');
  if (!v) return v.error();
  return WheelPair{(*v)[0], (*v)[1]};
}

Result<WheelPair> ParsePosition(std::string_view line) {
  Result<std::array<std::int64_t, 2>> v = Values<2>(line, 'H');
  if (!v) return v.error();
  for (std::int64_t x : *v) {
    if (x < INT32_MIN || x > INT32_MAX)
      return Bad(line, "a position counter beyond 32 bits");
  }
  return WheelPair{(*v)[0], (*v)[1]};
}

Result<std::array<int, 8>> ParseSensors(std::string_view line) {
  Result<std::array<std::int64_t, 8>> v = Values<8>(line, 'N');
  if (!v) return v.error();
  std::array<int, 8> out{};
  for (int k = 0; k < 8; ++k) {
    if ((*v)[k] < 0 || (*v)[k] > 1023)
      return Bad(line, "a proximity value beyond 0..1023");
    out[k] = static_cast<int>((*v)[k]);
  }
  return out;
}

Result<std::array<int, 6>> ParseStatus(std::string_view line) {
  Result<std::array<std::int64_t, 6>> v = Values<6>(line, 'K');
  if (!v) return v.error();
  std::array<int, 6> out{};
  for (int k = 0; k < 6; ++k) out[k] = static_cast<int>((*v)[k]);
  return out;
}

Result<Version> ParseVersion(std::string_view line) {
  Result<Reply> r = ParseReply(line, 'B');
  if (!r) return r.error();
  if (r->fields.size() != 2) return Bad(line, "expected two version fields");
  return Version{r->fields[0], r->fields[1]};
}

Result<Command> ParseCommand(std::string_view line) {
  const std::string_view s = Trim(line);
  if (s.empty()) return Error{"empty command", "khepera"};
  if (!std::isupper(static_cast<unsigned char>(s[0]))) {
    return Error{"a command starts with an upper-case letter", "khepera"};
  }
  Command c;
  c.letter = s[0];
  if (s.size() == 1) return c;
  if (s[1] != ',') return Error{"expected ',' after the command letter", "khepera"};
  for (std::string_view f : Split(s.substr(2))) {
    const auto v = Integer(f);
    if (!v) return Error{"command arguments must be integers", "khepera"};
    c.args.push_back(*v);
  }
  return c;
}

}  // namespace topocover::khepera
