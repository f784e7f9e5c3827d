// The emulator behind a pseudo-terminal, driven as a client would drive the robot.
#include "topocover/khepera/emulator.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <numbers>
#include <thread>

namespace topocover::khepera {
namespace {

KheperaWorld Box() { return BoxWorld(600, 600); }

class Client {
 public:
  explicit Client(const std::string& path) {
    fd_ = open(path.c_str(), O_RDWR | O_NOCTTY);
    termios t{};
    tcgetattr(fd_, &t);
    cfmakeraw(&t);
    tcsetattr(fd_, TCSANOW, &t);
  }
  ~Client() {
    if (fd_ >= 0) close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  // Sends a command and reads one reply line (up to LF) within `timeout_ms`.
  std::string Exchange(const std::string& command, int timeout_ms = 2000) {
    if (write(fd_, command.data(), command.size()) !=
        static_cast<ssize_t>(command.size()))
      return "";
    std::string reply;
    const auto end =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 10) <= 0) continue;
      char c;
      if (read(fd_, &c, 1) != 1) continue;
      reply += c;
      if (c == '\n') return reply;
    }
    return reply;
  }

 private:
  int fd_ = -1;
};

TEST(Emulator, AnswersLikeAKheperaOnAPty) {
  EmulatorOptions o;
  o.speedup = 10;
  Result<std::unique_ptr<Emulator>> e =
      Emulator::Open(KheperaModel(Box(), {300, 100, std::numbers::pi / 2}), o);
  ASSERT_TRUE(e.ok()) << e.error().ToString();
  (*e)->Start();
  Client c((*e)->slave_path());
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.Exchange("B\r"), "b,5.02,5.01\r\n");
  EXPECT_EQ(c.Exchange("G,0,0\r\n"), "g\r\n");                  // CR LF accepted
  EXPECT_EQ(c.Exchange("D,5,5\n"), "d\r\n");                    // LF accepted
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // 1 s of world time
  const std::string h = c.Exchange("H\r");
  ASSERT_EQ(h.substr(0, 2), "h,");
  const long left = std::stol(h.substr(2));
  EXPECT_GT(left, 300);
  EXPECT_LT(left, 800);
  EXPECT_EQ(c.Exchange("Q\r"), "z,Protocol error\r\n");
  EXPECT_GE((*e)->commands_handled(), 5);
}

TEST(Emulator, ReplyLatencyFollowsTheBaudRate) {
  EmulatorOptions o;  // 9600 baud, real time
  Result<std::unique_ptr<Emulator>> e =
      Emulator::Open(KheperaModel(Box(), {300, 300, 0}), o);
  ASSERT_TRUE(e.ok());
  (*e)->Start();
  Client c((*e)->slave_path());
  const auto t0 = std::chrono::steady_clock::now();
  const std::string n = c.Exchange("N\r");
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
          .count();
  ASSERT_EQ(n.substr(0, 2), "n,");
  // About 30 to 45 bytes at 1.15 ms each.
  EXPECT_GT(ms, 1.1 * 0.9 * static_cast<double>(n.size()));
}

TEST(Emulator, OptionsAreChecked) {
  EmulatorOptions o;
  o.baud = 1234;
  EXPECT_FALSE(Emulator::Open(KheperaModel(Box(), {300, 300, 0}), o).ok());
}

}  // namespace
}  // namespace topocover::khepera
