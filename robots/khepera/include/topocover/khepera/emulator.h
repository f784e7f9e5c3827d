// A Khepera behind a pseudo-terminal: a client opens the slave end as it would the
// robot's serial port. Replies come after the latency the baud rate implies (11
// bits per byte: 8 data, 2 stop, 1 start), the world advances every 10 ms, and
// `speedup` runs both N times faster than real time.
#pragma once

#include "topocover/core/error.h"
#include "topocover/khepera/khepera_model.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace topocover::khepera {

struct EmulatorOptions {
  int baud = 9600;
  double speedup = 1.0;
  // A stable symlink to the pty's slave (empty: none).
  std::string link;
  // Truth CSV (t_s, x_mm, y_mm, theta_rad) written every 10 ms of world time.
  std::string truth_path;
  bool IsValid(std::string* error) const;
};

class Emulator {
 public:
  // Opens the pty; the model is driven by the emulator's thread once Start()ed.
  static Result<std::unique_ptr<Emulator>> Open(KheperaModel model,
                                                const EmulatorOptions& options);
  ~Emulator();

  const std::string& slave_path() const { return slave_path_; }
  // Runs until Stop() (or the destructor).
  void Start();
  void Stop();
  long long commands_handled() const { return commands_; }

 private:
  Emulator(KheperaModel model, const EmulatorOptions& options);
  void Loop();

  KheperaModel model_;
  EmulatorOptions options_;
  int master_ = -1;
  int spare_slave_ = -1;  // keeps the pty alive between clients
  std::string slave_path_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<long long> commands_{0};
};

}  // namespace topocover::khepera
