// The serial transport against a scripted peer on a pty, and against the emulator.
#include "topocover/khepera/serial_transport.h"

#include "topocover/khepera/emulator.h"
#include "topocover/khepera/khepera_robot.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <numbers>
#include <thread>
#include <vector>

namespace topocover::khepera {
namespace {

// A pty whose master end a test thread scripts: it reads what the client sent and
// answers as told.
class ScriptedPeer {
 public:
  ScriptedPeer() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    grantpt(master_);
    unlockpt(master_);
    char name[128];
    ptsname_r(master_, name, sizeof name);
    slave_ = name;
    termios t{};
    tcgetattr(master_, &t);
    cfmakeraw(&t);
    tcsetattr(master_, TCSANOW, &t);
  }
  ~ScriptedPeer() {
    if (thread_.joinable()) thread_.join();
    if (master_ >= 0) close(master_);
  }
  const std::string& slave() const { return slave_; }
  // Reads one command line from the client (up to CR), within 2 s.
  std::string ReadCommand() {
    std::string line;
    for (int k = 0; k < 400; ++k) {
      pollfd p{master_, POLLIN, 0};
      if (poll(&p, 1, 5) <= 0) continue;
      char c;
      if (read(master_, &c, 1) != 1) continue;
      line += c;
      if (c == '\r') return line;
    }
    return line;
  }
  void Write(const std::string& s) { (void)!write(master_, s.data(), s.size()); }
  void CloseMaster() {
    close(master_);
    master_ = -1;
  }
  void Join() {
    if (thread_.joinable()) thread_.join();
  }
  void Run(std::function<void(ScriptedPeer&)> script) {
    thread_ = std::thread([this, script] { script(*this); });
  }

 private:
  int master_ = -1;
  std::string slave_;
  std::thread thread_;
};

SerialOptions Fast() {
  SerialOptions o;
  o.timeout_s = 0.2;
  o.retries = 2;
  return o;
}

TEST(SerialTransport, SendsTheExactBytesAndReturnsTheReply) {
  ScriptedPeer peer;
  std::string received;
  peer.Run([&](ScriptedPeer& p) {
    received = p.ReadCommand();
    p.Write("d\r\n");
  });
  auto t = SerialTransport::Open(peer.slave(), Fast());
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  Result<std::string> r = (*t)->Exchange("D,5,-5\r");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(*r, "d");
  peer.Join();
  EXPECT_EQ(received, "D,5,-5\r");
}

TEST(SerialTransport, ResynchronisesAfterGarbage) {
  ScriptedPeer peer;
  peer.Run([](ScriptedPeer& p) {
    p.ReadCommand();
    p.Write("\x01\xff garbage\r\nd\r\nh,12,34\r\n");  // noise and a stale reply first
  });
  auto t = SerialTransport::Open(peer.slave(), Fast());
  ASSERT_TRUE(t.ok());
  Result<std::string> r = (*t)->Exchange("H\r");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(*r, "h,12,34");
  EXPECT_EQ((*t)->stats().dropped_lines, 2);
}

TEST(SerialTransport, RetriesAfterATimeoutThenSucceeds) {
  ScriptedPeer peer;
  peer.Run([](ScriptedPeer& p) {
    p.ReadCommand();  // the first attempt gets no answer
    p.ReadCommand();  // the retry does
    p.Write("n,1,2,3,4,5,6,7,8\r\n");
  });
  auto t = SerialTransport::Open(peer.slave(), Fast());
  ASSERT_TRUE(t.ok());
  Result<std::string> r = (*t)->Exchange("N\r");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ((*t)->stats().timeouts, 1);
  EXPECT_EQ((*t)->stats().retries, 1);
}

TEST(SerialTransport, GivesUpAfterBoundedRetries) {
  ScriptedPeer peer;
  peer.Run([](ScriptedPeer& p) {
    for (int k = 0; k < 3; ++k) p.ReadCommand();
  });
  auto t = SerialTransport::Open(peer.slave(), Fast());
  ASSERT_TRUE(t.ok());
  const auto t0 = std::chrono::steady_clock::now();
  Result<std::string> r = (*t)->Exchange("B\r");
  const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("after 3 attempts"), std::string::npos);
  EXPECT_LT(s, 1.5);  // 3 x 0.2 s, not a hang
}

TEST(SerialTransport, LinesThatAreNotTheReplyAreNamedAsSuch) {
  // A garbled link is not a silent one: the error says what came.
  ScriptedPeer peer;
  peer.Run([](ScriptedPeer& p) {
    for (int k = 0; k < 3; ++k) {
      p.ReadCommand();
      p.Write("#?!\r\n");
    }
  });
  auto t = SerialTransport::Open(peer.slave(), Fast());
  ASSERT_TRUE(t.ok());
  Result<std::string> r = (*t)->Exchange("B\r");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no valid reply to 'B' after 3 attempts"),
            std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("3 lines came that were not its reply"),
            std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("'#?!'"), std::string::npos) << r.error().message;
}

TEST(KheperaRobot, AFailedFirstExchangeStillStopsTheMotors) {
  // The robot answers its version query with garbage: the connection fails, and the
  // last thing sent is D,0,0 (it may have been left moving).
  ScriptedPeer peer;
  std::vector<std::string> received;
  peer.Run([&](ScriptedPeer& p) {
    for (int k = 0; k < 12; ++k) {
      const std::string c = p.ReadCommand();
      if (c.empty()) break;
      received.push_back(c);
      p.Write(c[0] == 'D' ? "d\r\n" : "v,garbled\r\n");
      if (c[0] == 'D') break;
    }
  });
  auto t = SerialTransport::Open(peer.slave(), Fast());
  ASSERT_TRUE(t.ok());
  Result<std::unique_ptr<KheperaRobot>> robot = KheperaRobot::Connect(t->get(), {});
  EXPECT_FALSE(robot.ok());
  peer.Join();
  ASSERT_FALSE(received.empty());
  EXPECT_EQ(received.front()[0], 'B');  // the version query
  EXPECT_EQ(received.back(), "D,0,0\r");
}

TEST(SerialTransport, ADisconnectIsAnError) {
  ScriptedPeer peer;
  auto t = SerialTransport::Open(peer.slave(), Fast());
  ASSERT_TRUE(t.ok());
  peer.CloseMaster();
  Result<std::string> r = (*t)->Exchange("B\r");
  ASSERT_FALSE(r.ok());
}

TEST(SerialTransport, TalksToTheEmulator) {
  const KheperaWorld w = BoxWorld(600, 600);
  EmulatorOptions eo;
  eo.speedup = 10;
  auto e = Emulator::Open(KheperaModel(w, {300, 300, 0}), eo);
  ASSERT_TRUE(e.ok());
  (*e)->Start();
  auto t = SerialTransport::Open((*e)->slave_path(), Fast());
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  EXPECT_EQ(*(*t)->Exchange("B\r"), "b,5.02,5.01");
  EXPECT_EQ(*(*t)->Exchange("G,0,0\r"), "g");
  const Result<std::string> n = (*t)->Exchange("N\r");
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(n->substr(0, 2), "n,");
}

Result<std::unique_ptr<Emulator>> FaultyEmulator(const std::string& faults) {
  EmulatorOptions eo;
  eo.speedup = 10;
  Result<FaultOptions> f = ParseFaults(faults);
  EXPECT_TRUE(f.ok()) << f.error().ToString();
  eo.faults = *f;
  return Emulator::Open(KheperaModel(BoxWorld(600, 600), {300, 300, 0}), eo);
}

TEST(SerialTransport, SurvivesDroppedAndGarbledReplies) {
  auto e = FaultyEmulator("drop=0.2,garble=0.2,seed=3");
  ASSERT_TRUE(e.ok());
  (*e)->Start();
  SerialOptions so = Fast();
  so.timeout_s = 0.05;
  so.retries = 10;
  auto t = SerialTransport::Open((*e)->slave_path(), so);
  ASSERT_TRUE(t.ok());
  int ok = 0;
  for (int k = 0; k < 50; ++k) {
    Result<std::string> r = (*t)->Exchange("H\r");
    if (r && r->rfind("h,", 0) == 0) ++ok;
  }
  EXPECT_GE(ok, 48);  // garbling can still turn a reply into another valid-looking line
  EXPECT_GT((*t)->stats().retries, 0);
}

TEST(SerialTransport, ADisconnectDuringARunStopsItWithAnError) {
  auto e = FaultyEmulator("disconnect=0.5");
  ASSERT_TRUE(e.ok());
  (*e)->Start();
  auto t = SerialTransport::Open((*e)->slave_path(), Fast());
  ASSERT_TRUE(t.ok());
  EXPECT_TRUE((*t)->Exchange("B\r").ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // 1.5 s of world time
  EXPECT_TRUE((*e)->disconnected());
  EXPECT_FALSE((*t)->Exchange("B\r").ok());
}

TEST(Faults, ParseAndRefuse) {
  Result<FaultOptions> f =
      ParseFaults("drop=0.02,garble=0.01,stall=0.05:1.5,disconnect=30,seed=9");
  ASSERT_TRUE(f.ok()) << f.error().ToString();
  EXPECT_DOUBLE_EQ(f->stall_s, 1.5);
  EXPECT_DOUBLE_EQ(f->disconnect_at_s, 30);
  EXPECT_EQ(f->seed, 9u);
  EXPECT_FALSE(ParseFaults("drop=2").ok());
  EXPECT_FALSE(ParseFaults("smoke=0.1").ok());
  EXPECT_FALSE(ParseFaults("drop=x").ok());
  EXPECT_FALSE(ParseFaults("drop").ok());
}

TEST(SerialTransport, AMissingPortIsNamed) {
  auto t = SerialTransport::Open("/dev/nonexistent-khepera", Fast());
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().source, "/dev/nonexistent-khepera");
}

}  // namespace
}  // namespace topocover::khepera
