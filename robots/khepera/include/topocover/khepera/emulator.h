// A Khepera behind a pseudo-terminal: a client opens the slave end as it would the
// robot's serial port. Two clocks:
//  - wall clock (default): replies come after the latency the baud rate implies (11
//    bits per byte: 8 data, 2 stop, 1 start), the world advances every 10 ms of host
//    time, and `speedup` runs both N times faster than real time. For hardware-in-the-
//    loop realism: a trial's outcome depends on how busy the host is.
//  - lockstep (virtual time): the world advances only by what the exchanges cost in
//    the robot's time (the command's bytes, the processing latency, the reply's bytes,
//    and a client's timeout where a reply never comes), never by the host's clock,
//    and every reply is written at once. A trial is then the same for a given arena,
//    seed and options on any host, as fast as the two processes can exchange lines.
#pragma once

#include "topocover/core/error.h"
#include "topocover/khepera/khepera_model.h"

#include <atomic>
#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <thread>

namespace topocover::khepera {

// Faults to inject, seeded: each reply is dropped, garbled (one to three bytes
// replaced by random ones) or stalled with the given probability, and the link is cut
// at a given world time.
struct FaultOptions {
  double drop_rate = 0.0;
  double garble_rate = 0.0;
  double stall_rate = 0.0;
  double stall_s = 0.5;          // world seconds a stalled reply is held
  double disconnect_at_s = 0.0;  // world time of the disconnect; 0 = never
  // From this world time on, every proximity reply reads 1023 on all eight sensors
  // (a sensor or cable fault); 0 = never.
  double saturate_at_s = 0.0;
  std::uint64_t seed = 1;
  bool IsValid(std::string* error) const;
};

// Parses "drop=0.02,garble=0.01,stall=0.01:0.5,disconnect=30,saturate=20,seed=7";
// errors name the part that is wrong.
Result<FaultOptions> ParseFaults(const std::string& text);

struct EmulatorOptions {
  int baud = 9600;
  double speedup = 1.0;
  // A stable symlink to the pty's slave (empty: none).
  std::string link;
  // Truth CSV (t_s, x_mm, y_mm, theta_rad) written every 10 ms of world time, with
  // `truth_origin` added to the positions (the arena's `origin`: truth in floor mm).
  std::string truth_path;
  Point2d truth_origin;
  FaultOptions faults;
  // Virtual time (see above); `speedup` is then unused.
  bool lockstep = false;
  // Lockstep: the robot's time to act on a command once its last byte is in, s.
  double processing_s = 0.001;
  // Lockstep: the robot time that passes before the client sends again when a reply
  // is dropped or stalled past it (the client's reply deadline, s).
  double client_timeout_s = 0.05;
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
  bool disconnected() const { return disconnected_; }

 private:
  Emulator(KheperaModel model, const EmulatorOptions& options);
  void Loop();
  void LockstepLoop();
  // Closes both ends of the pty: the client reads end of file.
  void Disconnect();
  // One 10 ms tick of the world, and its truth line.
  void Tick(std::ofstream* truth);
  // The faults drawn for one reply (a garbled reply is changed in place).
  enum class FaultDraw { kNone, kDrop, kStall };
  FaultDraw DrawFaults(std::string* reply, std::mt19937_64* rng) const;
  // A proximity reply read as saturated once faults.saturate_at_s has passed.
  void SaturateSensors(std::string* reply) const;

  KheperaModel model_;
  EmulatorOptions options_;
  int master_ = -1;
  int spare_slave_ = -1;  // keeps the pty alive between clients
  std::string slave_path_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<long long> commands_{0};
  std::atomic<bool> disconnected_{false};
};

}  // namespace topocover::khepera
