// Coverage trials end to end: `topocover emulate` on a pty, `topocover khepera` on
// it, C and L from the emulator's truth by `topocover metrics` (the code the video
// pipeline uses). Guards below the levels measured in docs/khepera.md: a trial's
// path depends on the timing of its exchanges (which sensor noise each read draws,
// how far the robot rolls between polls), so C moves by a few points and L by up to
// 15% from run to run.
#include "cli_runner.h"
#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using topocover::testing::Topocover;

const fs::path kArenas = fs::path(TOPOCOVER_DATASETS_DIR) / "arenas";

// A child process (argv split on spaces), stopped with SIGINT when dropped.
class Child {
 public:
  explicit Child(const std::string& args) {
    std::vector<std::string> words{TOPOCOVER_BINARY};
    std::stringstream ss(args);
    for (std::string w; ss >> w;) words.push_back(w);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() { Stop(SIGINT); }
  int Stop(int sig) {
    if (pid_ <= 0) return -1;
    kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // Waits for the process to end by itself; its exit code.
  int Wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
};

struct Trial {
  int exit_code = -1;
  nlohmann::json summary;             // the log's last line
  std::vector<nlohmann::json> lines;  // the whole log, every line parsed
  nlohmann::json metrics;             // C and L from the truth
};

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("topocover_khepera_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WaitFor(const fs::path& p) {
  for (int k = 0; k < 100 && !fs::exists(p); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

std::vector<nlohmann::json> ReadLog(const fs::path& log) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << "not JSON: " << line;
    lines.push_back(std::move(j));
  }
  return lines;
}

// Emulator at 10 times real time; replies are awaited 50 ms of wall time, 8 more
// times (a loaded machine can starve the emulator for a while).
Trial RunTrial(const std::string& name, const fs::path& arena, const std::string& faults,
               const std::string& extra = "", const std::string& timeout = "0.05") {
  const fs::path dir = Fresh(name);
  Trial t;
  {
    Child emulator("emulate --arena " + arena.string() +
                   " --speedup 10 --baud 115200 --link " + (dir / "kh").string() +
                   " --truth " + (dir / "truth.csv").string() +
                   (faults.empty() ? "" : " --faults " + faults));
    WaitFor(dir / "kh");
    const auto r =
        Topocover("khepera --port " + (dir / "kh").string() +
                      " --baud 115200 --timeout " + timeout + " --retries 10 --log " +
                      (dir / "trial.jsonl").string() + " --json " + extra,
                  false);
    t.exit_code = r.exit_code;
  }
  t.lines = ReadLog(dir / "trial.jsonl");
  if (!t.lines.empty()) t.summary = t.lines.back();
  const auto m = Topocover("metrics --truth " + (dir / "truth.csv").string() +
                               " --arena " + arena.string() + " --json",
                           false);
  if (m.exit_code == 0) t.metrics = nlohmann::json::parse(m.out);
  return t;
}

void ExpectCompleteTrial(const Trial& t, double min_c, double max_l) {
  EXPECT_EQ(t.exit_code, 0) << t.summary.dump();
  ASSERT_FALSE(t.lines.empty());
  EXPECT_EQ(t.lines.front()["type"], "start");
  EXPECT_EQ(t.summary["type"], "end");
  EXPECT_EQ(t.summary["reason"], "coverage complete");
  EXPECT_EQ(t.summary["motors_stopped"], true);
  ASSERT_TRUE(t.metrics.contains("C")) << t.metrics.dump();
  const double c = t.metrics["C"], l = t.metrics["L"];
  std::printf("C %.3f L %.3f encoder %.0f mm truth %.0f mm, %.1f s, %lld retries\n", c, l,
              t.summary["encoder_path_mm"].get<double>(),
              t.metrics["path_length_mm"].get<double>(),
              t.summary["duration_s"].get<double>(),
              t.summary["retries"].get<long long>());
  EXPECT_GE(c, min_c);
  EXPECT_LE(l, max_l);
  // The encoders' path and the true one agree (no wheel slip: no collision).
  EXPECT_NEAR(t.summary["encoder_path_mm"].get<double>(),
              t.metrics["path_length_mm"].get<double>(),
              0.02 * t.metrics["path_length_mm"].get<double>());
}

// The goals: C at least 95% and L at most 1.2 on the embedded arena and
// two more (the thesis's real Khepera: 85% and about 1.2).
constexpr double kGoalC = 0.95, kGoalL = 1.2;

TEST(KheperaTrial, TheEmbeddedArena) {
  // Measured 0.956 to 0.964, L 1.15 to 1.16 (docs/khepera.md). The strips the
  // cylinder and the box's corner block go past them on one side.
  const fs::path run = fs::temp_directory_path() / "topocover_khepera_cli_box_run";
  fs::remove_all(run);
  const Trial t =
      RunTrial("box", kArenas / "khepera_box_cylinder.env", "", "--out " + run.string());
  ExpectCompleteTrial(t, kGoalC, kGoalL);
  EXPECT_GE(t.summary["bypasses"].get<long long>(), 1);
  // --out: the run for the browser viewer, which topocover view reads too.
  EXPECT_TRUE(fs::exists(run / "report.html"));
  const auto v = Topocover("view " + (run / "run.json").string() + " --out " +
                           (run / "again.html").string());
  EXPECT_EQ(v.exit_code, 0) << v.out;
  std::ifstream in(run / "run.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GT(j["trace"].size(), 50u);
  EXPECT_GT(j["map"]["nodes"].size(), 5u);
}

TEST(KheperaTrial, TwoRoomsAndADoor) {
  // Measured 0.979 to 0.983, L 1.100 to 1.105 in 23 of 24 runs of this controller
  // (docs/khepera.md); a run that also drives a band pass along the dividing wall
  // in the west room gives C 0.99, L 1.17 (one, and 3 of 34 runs of its
  // earlier versions).
  // Before a reading past its sensor's range named weakly, 2 runs in 22
  // split the map (a side sensor named the free cell before the dividing wall) and
  // travelled back twice: L 1.22. The room beyond the door starts 70 mm from the
  // dividing wall: its first strip follows the wall and is driven back along it.
  const Trial t = RunTrial("rooms", kArenas / "khepera_two_rooms.env", "");
  ExpectCompleteTrial(t, kGoalC, kGoalL);
  EXPECT_GT(t.summary["wall_follows"].get<long long>(), 0);
  EXPECT_GT(t.summary["band_passes"].get<long long>(), 0);
}

TEST(KheperaTrial, AnLShapedArena) {
  // Measured 0.977 to 0.987, L 1.07 to 1.08.
  ExpectCompleteTrial(RunTrial("lshape", kArenas / "khepera_l_shape.env", ""), kGoalC,
                      kGoalL);
}

TEST(KheperaTrial, FourPillars) {
  // Not one of the three the goals are asked of: measured 0.93 to 0.94, L 1.25 or
  // 1.34 (two decompositions: cells beside the pillars that free views clear let the
  // robot in, and a contact there splits the map again; rings round the pillars);
  // guarded below that.
  ExpectCompleteTrial(RunTrial("pillars", kArenas / "khepera_pillars.env", ""), 0.85,
                      1.45);
}

TEST(KheperaTrial, CompletesThroughDroppedAndGarbledReplies) {
  // A lost reply is waited for 20 ms (0.2 s of robot time, 8 mm of travel).
  const Trial t = RunTrial("faults", kArenas / "khepera_box_cylinder.env",
                           "drop=0.02,garble=0.01,seed=3", "", "0.02");
  // Measured 0.944 to 0.965, L 1.16 to 1.27: the faults move the timing, and so
  // the path (and whether the box's corner is passed).
  ExpectCompleteTrial(t, 0.90, 1.35);
  EXPECT_GT(t.summary["retries"].get<long long>(), 50);
}

TEST(KheperaTrial, ADisconnectStopsTheTrialWithItsLogIntact) {
  const Trial t =
      RunTrial("disconnect", kArenas / "khepera_box_cylinder.env", "disconnect=30");
  EXPECT_EQ(t.exit_code, 1);
  ASSERT_GT(t.lines.size(), 100u);
  EXPECT_EQ(t.summary["type"], "end");
  EXPECT_NE(t.summary["reason"].get<std::string>().find("disconnected"),
            std::string::npos)
      << t.summary.dump();
  EXPECT_EQ(t.summary["finished"], false);
  // The stop was tried: the last exchange is D,0,0, which the cut cable refused.
  const nlohmann::json* last = nullptr;
  for (const nlohmann::json& j : t.lines)
    if (j["type"] == "exchange") last = &j;
  ASSERT_NE(last, nullptr);
  EXPECT_EQ((*last)["command"], "D,0,0");
}

TEST(KheperaTrial, SigintStopsTheMotors) {
  const fs::path dir = Fresh("sigint");
  Child emulator("emulate --speedup 10 --baud 115200 --link " + (dir / "kh").string());
  WaitFor(dir / "kh");
  Child trial("khepera --port " + (dir / "kh").string() +
              " --baud 115200 --timeout 0.05 --retries 8" + " --log " +
              (dir / "trial.jsonl").string());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(trial.Stop(SIGINT), 1);
  const std::vector<nlohmann::json> lines = ReadLog(dir / "trial.jsonl");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back()["reason"], "stopped by SIGINT");
  EXPECT_EQ(lines.back()["motors_stopped"], true);
  const nlohmann::json& stop = lines[lines.size() - 2];
  EXPECT_EQ(stop["command"], "D,0,0");
  EXPECT_EQ(stop["reply"], "d");
}

TEST(KheperaTrial, ABadPortIsNamed) {
  const auto r = Topocover("khepera --port /nonexistent/tty");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("/nonexistent/tty"), std::string::npos) << r.out;
  EXPECT_EQ(Topocover("khepera --port /dev/null --baud 1234").exit_code, 2);
  const auto gap = Topocover("khepera --port /dev/null --wall-gap -3");
  EXPECT_EQ(gap.exit_code, 2);
  EXPECT_NE(gap.out.find("--wall-gap"), std::string::npos) << gap.out;
  const auto approach = Topocover("khepera --port /dev/null --approach-gap 25");
  EXPECT_EQ(approach.exit_code, 2);
  EXPECT_NE(approach.out.find("--approach-gap"), std::string::npos) << approach.out;
}

}  // namespace
