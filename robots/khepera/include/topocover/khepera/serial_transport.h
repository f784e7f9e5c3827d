// The serial link to a Khepera on Boost.Asio's serial_port (kept out of this
// header): 8 data bits, no parity, 2 stop bits, no flow control; one command in
// flight at a time, a deadline per command, bounded retries, and
// resynchronisation after garbage (input is dropped up to a line that starts with
// the expected letter). Failures are Error values: timeout, disconnect.
#pragma once

#include "topocover/core/error.h"

#include <functional>
#include <memory>
#include <optional>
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

// One command and what came of it, for trial logs.
struct ExchangeRecord {
  std::string command;               // without its CR
  std::optional<std::string> reply;  // the reply line, or nullopt on failure
  std::string error;                 // why there is no reply
  double start_s = 0.0;              // since the transport was opened
  double duration_s = 0.0;
  int attempts = 1;
  long long dropped_lines = 0;  // lines dropped while resynchronising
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
  // Called after every exchange, successful or not.
  void SetObserver(std::function<void(const ExchangeRecord&)> observer) {
    observer_ = std::move(observer);
  }

 private:
  SerialTransport();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SerialOptions options_;
  Result<std::string> ExchangeOnce(const std::string& command, int* attempts);
  TransportStats stats_;
  std::string port_;
  std::function<void(const ExchangeRecord&)> observer_;
  double opened_at_s_ = 0.0;
};

}  // namespace topocover::khepera
