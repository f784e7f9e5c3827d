#include "topocover/khepera/emulator.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <random>

namespace topocover::khepera {

bool FaultOptions::IsValid(std::string* error) const {
  for (double r : {drop_rate, garble_rate, stall_rate}) {
    if (!(r >= 0 && r <= 1)) {
      if (error) *error = "fault rates must be in [0, 1]";
      return false;
    }
  }
  if (!(stall_s >= 0) || !(disconnect_at_s >= 0) || !(saturate_at_s >= 0)) {
    if (error) *error = "stall, disconnect and saturate times must not be negative";
    return false;
  }
  return true;
}

Result<FaultOptions> ParseFaults(const std::string& text) {
  FaultOptions f;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string part = text.substr(start, end - start);
    const std::size_t eq = part.find('=');
    if (eq == std::string::npos)
      return Error{"expected key=value, got '" + part + "'", ""};
    const std::string key = part.substr(0, eq), value = part.substr(eq + 1);
    try {
      std::size_t used = 0;
      if (key == "drop") {
        f.drop_rate = std::stod(value, &used);
      } else if (key == "garble") {
        f.garble_rate = std::stod(value, &used);
      } else if (key == "stall") {
        const std::size_t colon = value.find(':');
        f.stall_rate = std::stod(value.substr(0, colon), &used);
        if (colon != std::string::npos) {
          std::size_t more = 0;
          f.stall_s = std::stod(value.substr(colon + 1), &more);
          used = colon + 1 + more;
        }
      } else if (key == "disconnect") {
        f.disconnect_at_s = std::stod(value, &used);
      } else if (key == "saturate") {
        f.saturate_at_s = std::stod(value, &used);
      } else if (key == "seed") {
        f.seed = std::stoull(value, &used);
      } else {
        return Error{"unknown fault '" + key +
                         "' (expected drop, garble, stall, disconnect, saturate, seed)",
                     ""};
      }
      if (used != value.size()) return Error{"bad value in '" + part + "'", ""};
    } catch (const std::exception&) {
      return Error{"bad value in '" + part + "'", ""};
    }
    start = end + 1;
  }
  std::string why;
  if (!f.IsValid(&why)) return Error{why, ""};
  return f;
}

bool EmulatorOptions::IsValid(std::string* error) const {
  if (!faults.IsValid(error)) return false;
  if (!(processing_s >= 0 && processing_s <= 1) ||
      !(client_timeout_s > 0 && client_timeout_s <= 60)) {
    if (error)
      *error =
          "the processing latency must be in [0, 1] s and the client's timeout in "
          "(0, 60] s";
    return false;
  }
  for (int b : {9600, 19200, 38400, 57600, 115200}) {
    if (baud == b) {
      if (!(speedup > 0 && speedup <= 1000)) {
        if (error) *error = "the speed-up must be in (0, 1000]";
        return false;
      }
      return true;
    }
  }
  if (error) *error = "the baud rate must be 9600, 19200, 38400, 57600 or 115200";
  return false;
}

Emulator::Emulator(KheperaModel model, const EmulatorOptions& options)
    : model_(std::move(model)), options_(options) {}

Result<std::unique_ptr<Emulator>> Emulator::Open(KheperaModel model,
                                                 const EmulatorOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Error{why, "emulator"};
  // The truth file is written as the world moves: it must be writable now, not found
  // wanting at the end of a trial.
  if (!options.truth_path.empty() && !std::ofstream(options.truth_path)) {
    return Error{std::string("cannot write the truth file: ") + std::strerror(errno),
                 options.truth_path};
  }
  std::unique_ptr<Emulator> e(new Emulator(std::move(model), options));
  e->master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (e->master_ < 0 || grantpt(e->master_) != 0 || unlockpt(e->master_) != 0) {
    return Error{std::string("cannot open a pseudo-terminal: ") + std::strerror(errno),
                 "emulator"};
  }
  char name[128];
  if (ptsname_r(e->master_, name, sizeof name) != 0) {
    return Error{"cannot name the pseudo-terminal", "emulator"};
  }
  e->slave_path_ = name;
  // Raw on both ends; the spare slave descriptor keeps reads of the master from
  // failing (EIO) while no client has the port open.
  e->spare_slave_ = open(name, O_RDWR | O_NOCTTY);
  for (int fd : {e->master_, e->spare_slave_}) {
    termios t{};
    if (tcgetattr(fd, &t) == 0) {
      cfmakeraw(&t);
      tcsetattr(fd, TCSANOW, &t);
    }
  }
  if (!options.link.empty()) {
    std::error_code ec;
    std::filesystem::remove(options.link, ec);
    std::filesystem::create_symlink(e->slave_path_, options.link, ec);
    if (ec) return Error{"cannot create the link: " + ec.message(), options.link};
  }
  return e;
}

Emulator::~Emulator() {
  Stop();
  if (spare_slave_ >= 0) close(spare_slave_);
  if (master_ >= 0) close(master_);
  if (!options_.link.empty()) {
    std::error_code ec;
    std::filesystem::remove(options_.link, ec);
  }
}

void Emulator::Disconnect() {
  // The cable is pulled: both ends of the pty close, so the client reads EOF.
  close(master_);
  master_ = -1;
  if (spare_slave_ >= 0) close(spare_slave_);
  spare_slave_ = -1;
  disconnected_ = true;
}

void Emulator::Tick(std::ofstream* truth) {
  model_.Tick();
  if (*truth) {
    const Pose2d p = model_.pose();
    *truth << model_.time_s() << ',' << p.x + options_.truth_origin.x << ','
           << p.y + options_.truth_origin.y << ',' << p.theta << '\n';
  }
}

void Emulator::SaturateSensors(std::string* reply) const {
  const double at = options_.faults.saturate_at_s;
  if (at > 0 && model_.time_s() >= at && reply->rfind("n,", 0) == 0)
    *reply = "n,1023,1023,1023,1023,1023,1023,1023,1023\r\n";
}

Emulator::FaultDraw Emulator::DrawFaults(std::string* reply, std::mt19937_64* rng) const {
  const FaultOptions& f = options_.faults;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  if (f.drop_rate > 0 && uniform(*rng) < f.drop_rate) return FaultDraw::kDrop;
  if (f.garble_rate > 0 && uniform(*rng) < f.garble_rate) {
    const int garbled = 1 + static_cast<int>((*rng)() % 3);
    for (int g = 0; g < garbled; ++g) {
      (*reply)[(*rng)() % reply->size()] = static_cast<char>((*rng)() % 256);
    }
  }
  if (f.stall_rate > 0 && uniform(*rng) < f.stall_rate) return FaultDraw::kStall;
  return FaultDraw::kNone;
}

void Emulator::Start() {
  running_ = true;
  thread_ = std::thread([this] { options_.lockstep ? LockstepLoop() : Loop(); });
}

void Emulator::Stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void Emulator::Loop() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const double tick_wall_s = 0.01 / options_.speedup;
  const double byte_wall_s = 11.0 / options_.baud / options_.speedup;
  std::ofstream truth;
  if (!options_.truth_path.empty()) {
    truth.open(options_.truth_path);
    truth << "t_s,x_mm,y_mm,theta_rad\n";
  }
  std::string line;
  struct Pending {
    double due_s;
    std::string bytes;
  };
  std::deque<Pending> out;
  long long ticks = 0;
  double busy_until = 0;  // the serial line is busy sending until then
  std::mt19937_64 fault_rng(options_.faults.seed);
  while (running_) {
    if (options_.faults.disconnect_at_s > 0 &&
        model_.time_s() >= options_.faults.disconnect_at_s) {
      Disconnect();
      return;
    }
    const double now = std::chrono::duration<double>(Clock::now() - start).count();
    // World time follows wall time.
    while ((ticks + 1) * tick_wall_s <= now) {
      Tick(&truth);
      ++ticks;
    }
    while (!out.empty() && out.front().due_s <= now) {
      const std::string& b = out.front().bytes;
      ssize_t written = write(master_, b.data(), b.size());
      (void)written;
      out.pop_front();
    }
    pollfd p{master_, POLLIN, 0};
    const double next =
        std::min(out.empty() ? 1e9 : out.front().due_s, (ticks + 1) * tick_wall_s);
    // Sleep until the next tick or reply is due (at most 5 ms), to the microsecond.
    const double wait_s = std::clamp(next - now, 50e-6, 5e-3);
    timespec wait{0, static_cast<long>(wait_s * 1e9)};
    if (ppoll(&p, 1, &wait, nullptr) > 0 && (p.revents & POLLIN)) {
      char buf[256];
      const ssize_t n = read(master_, buf, sizeof buf);
      for (ssize_t k = 0; k < n; ++k) {
        const char c = buf[k];
        if (c == '\r' || c == '\n') {
          if (line.empty()) continue;  // the LF of a CR LF
          std::string reply = model_.Handle(line + "\r");
          SaturateSensors(&reply);
          ++commands_;
          line.clear();
          const FaultDraw fault = DrawFaults(&reply, &fault_rng);
          if (fault == FaultDraw::kDrop) continue;
          const double delay = fault == FaultDraw::kStall
                                   ? options_.faults.stall_s / options_.speedup
                                   : 0.0;
          const double arrival =
              std::chrono::duration<double>(Clock::now() - start).count();
          // Receiving the command took its bytes' time already; the reply goes out
          // when the line is free, byte by byte.
          const double begin = std::max(arrival + delay, busy_until);
          busy_until = begin + byte_wall_s * static_cast<double>(reply.size());
          out.push_back({busy_until, reply});
        } else if (line.size() < 256) {
          line += c;
        }
      }
    }
  }
}

void Emulator::LockstepLoop() {
  const double byte_s = 11.0 / options_.baud;
  const double tick_s = 0.01;
  std::ofstream truth;
  if (!options_.truth_path.empty()) {
    truth.open(options_.truth_path);
    truth << "t_s,x_mm,y_mm,theta_rad\n";
  }
  long long ticks = 0;
  double now_s = 0;  // the robot's time
  // The world up to robot time t, tick by tick.
  auto advance = [&](double t) {
    now_s = t;
    while ((ticks + 1) * tick_s <= now_s + 1e-12) {
      Tick(&truth);
      ++ticks;
    }
  };
  std::mt19937_64 fault_rng(options_.faults.seed);
  const FaultOptions& f = options_.faults;
  std::string line, held;  // held: a stalled reply, sent before the next one
  while (running_) {
    if (f.disconnect_at_s > 0 && now_s >= f.disconnect_at_s) {
      Disconnect();
      return;
    }
    pollfd p{master_, POLLIN, 0};
    // Host time only paces the check of running_; it never moves the world.
    if (poll(&p, 1, 20) <= 0 || !(p.revents & POLLIN)) continue;
    char buf[256];
    const ssize_t n = read(master_, buf, sizeof buf);
    for (ssize_t k = 0; k < n; ++k) {
      const char c = buf[k];
      if (c == '\r' || c == '\n') {
        if (line.empty()) {
          advance(now_s + byte_s);  // the LF of a CR LF
          continue;
        }
        // The command's bytes and its terminator, then the robot acts on it.
        advance(now_s + byte_s * static_cast<double>(line.size() + 1) +
                options_.processing_s);
        std::string reply = model_.Handle(line + "\r");
        SaturateSensors(&reply);
        ++commands_;
        line.clear();
        const FaultDraw fault = DrawFaults(&reply, &fault_rng);
        const bool lost = fault == FaultDraw::kDrop;
        if (fault == FaultDraw::kStall) {
          if (f.stall_s < options_.client_timeout_s) {
            advance(now_s + f.stall_s);  // late, but within the client's deadline
          } else {
            // Past the deadline the client sends again; the late reply is still in
            // the robot's output and goes out before the next.
            advance(now_s + f.stall_s);
            held += reply;
            continue;
          }
        }
        if (lost) {
          advance(now_s + byte_s * static_cast<double>(reply.size()) +
                  options_.client_timeout_s);
          continue;
        }
        const std::string out = held + reply;
        held.clear();
        advance(now_s + byte_s * static_cast<double>(out.size()));
        ssize_t written = write(master_, out.data(), out.size());
        (void)written;
      } else if (line.size() < 256) {
        line += c;
      }
    }
  }
}

}  // namespace topocover::khepera
