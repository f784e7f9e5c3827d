// The serial link to a Khepera on Boost.Asio's serial_port (kept out of this
// header): 8 data bits, no parity, 2 stop bits, no flow control; one command in
// flight at a time, a deadline per command, bounded retries, and
// resynchronisation after garbage (input is dropped up to a line that starts with
// the expected letter). Failures are Error values: timeout, disconnect.
#pragma once

#include "topocover/core/error.h"

#include <memory>
#include <string>

namespace topocover::khepera {

struct SerialOptions {
  int baud = 9600;
  // Deadline for one reply, seconds.
  double timeout_s = 0.5;
  // Further attempts after a timeout.
  int retries = 2;
  bool IsValid(std::string* error) const;
};

struct TransportStats {
  long long commands = 0;
  long long retries = 0;
  long long timeouts = 0;
  long long dropped_lines = 0;  // lines discarded while resynchronising
};

class SerialTransport {
 public:
  static Result<std::unique_ptr<SerialTransport>> Open(const std::string& port,
                                                       const SerialOptions& options);
  ~SerialTransport();

  // Sends `command` (ended by CR) and returns the first reply line (CR LF
  // stripped) that starts with the lower case of the command's letter.
  Result<std::string> Exchange(const std::string& command);
  const TransportStats& stats() const { return stats_; }

 private:
  SerialTransport();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SerialOptions options_;
  TransportStats stats_;
  std::string port_;
};

}  // namespace topocover::khepera
