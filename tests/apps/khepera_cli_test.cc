// Coverage trials end to end: `topocover emulate` on a pty, `topocover khepera` on
// it, C and L from the emulator's truth by `topocover metrics` (the code the video
// pipeline uses). The emulator runs in virtual time (`--lockstep`), so a trial is the
// same on any host and its numbers are asserted as recorded (docs/khepera.md); one
// trial runs on the wall clock, guarded by a band.
#include "cli_runner.h"
#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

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
  fs::path dir;                       // its files: trial.jsonl, truth.csv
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

enum class Clock { kLockstep, kWall };

// The emulator in virtual time (or at 10 times real time with Clock::kWall); a lost
// reply costs `timeout` seconds of robot time, and the client waits as long for it,
// 10 more times. In virtual time without faults no reply is lost, and the client's
// wall-clock deadline is 2 s: a busy host that delays a reply a little must not make
// the client send again (the trial would then be another).
Trial RunTrial(const std::string& name, const fs::path& arena, const std::string& faults,
               const std::string& extra = "", const std::string& timeout = "0.05",
               Clock clock = Clock::kLockstep) {
  const fs::path dir = Fresh(name);
  const std::string deadline =
      clock == Clock::kLockstep && faults.empty() ? std::string("2") : timeout;
  Trial t;
  t.dir = dir;
  {
    Child emulator("emulate --arena " + arena.string() +
                   (clock == Clock::kLockstep ? " --lockstep --client-timeout " + timeout
                                              : std::string(" --speedup 10")) +
                   " --baud 115200 --link " + (dir / "kh").string() + " --truth " +
                   (dir / "truth.csv").string() +
                   (faults.empty() ? "" : " --faults " + faults));
    WaitFor(dir / "kh");
    const auto r =
        Topocover("khepera --port " + (dir / "kh").string() +
                      " --baud 115200 --timeout " + deadline + " --retries 10 --log " +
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

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void ExpectCompleteTrial(const Trial& t) {
  EXPECT_EQ(t.exit_code, 0) << t.summary.dump();
  ASSERT_FALSE(t.lines.empty());
  EXPECT_EQ(t.lines.front()["type"], "start");
  EXPECT_EQ(t.summary["type"], "end");
  EXPECT_EQ(t.summary["reason"], "coverage complete");
  EXPECT_EQ(t.summary["motors_stopped"], true);
  ASSERT_TRUE(t.metrics.contains("C")) << t.metrics.dump();
  std::printf(
      "C %.4f L %.4f encoder %.0f mm truth %.0f mm, %.1f s, %lld retries, "
      "%lld contacts\n",
      t.metrics["C"].get<double>(), t.metrics["L"].get<double>(),
      t.summary["encoder_path_mm"].get<double>(),
      t.metrics["path_length_mm"].get<double>(), t.summary["duration_s"].get<double>(),
      t.summary["retries"].get<long long>(), t.summary["contacts"].get<long long>());
  // The encoders' path and the true one agree (no wheel slip: no collision).
  EXPECT_NEAR(t.summary["encoder_path_mm"].get<double>(),
              t.metrics["path_length_mm"].get<double>(),
              0.02 * t.metrics["path_length_mm"].get<double>());
  // So does the controller's path by part, each command's straight line by the
  // encoders' odometry (docs/metrics.md), with every part counted.
  const nlohmann::json& parts = t.summary["path_by_part_mm"];
  double sum = 0;
  for (const auto& [name, mm] : parts.items()) {
    if (name != "total") sum += mm.get<double>();
  }
  EXPECT_NEAR(parts["total"].get<double>(), sum, 1e-6);
  EXPECT_NEAR(sum, t.metrics["path_length_mm"].get<double>(),
              0.02 * t.metrics["path_length_mm"].get<double>());
}

// A lockstep trial's numbers are its recorded ones (docs/khepera.md, "Measured"),
// to the printed digits: the trial is the same on any host.
void ExpectRecorded(const Trial& t, double c, double l) {
  ExpectCompleteTrial(t);
  ASSERT_TRUE(t.metrics["L"].is_number());
  EXPECT_NEAR(t.metrics["C"].get<double>(), c, 1e-4);
  EXPECT_NEAR(t.metrics["L"].get<double>(), l, 1e-4);
}

// The goals asked of the controller (C at least 95%, L at most 1.2, as the thesis's
// real Khepera reached 85% and about 1.2) were met under the raster definition that
// drew walls 10 mm thick; under the exact floor geometry (docs/metrics.md) the
// recorded trials fall short of C, by the floor left at strip ends and along walls
// (docs/khepera.md).

TEST(KheperaTrial, TheEmbeddedArena) {
  const fs::path run = fs::temp_directory_path() / "topocover_khepera_cli_box_run";
  fs::remove_all(run);
  const fs::path arena = kArenas / "khepera_box_cylinder.env";
  const Trial t =
      RunTrial("box", arena, "", "--out " + run.string() + " --arena " + arena.string());
  ExpectRecorded(t, 0.9149, 1.2609);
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
  // --arena: the run's metrics from its odometry on the arena's floor, near the
  // truth's (the emulated encoders slip only where the robot touches).
  EXPECT_EQ(j["metrics_source"], "odometry");
  EXPECT_NEAR(j["C"].get<double>(), t.metrics["C"].get<double>(), 0.003);
  EXPECT_NEAR(j["L"].get<double>(), t.metrics["L"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(j["coverage_curve"].back()[1].get<double>(), j["C"].get<double>());
  EXPECT_NEAR(j["productive_path_mm"].get<double>() + j["transit_path_mm"].get<double>(),
              j["path_length_mm"].get<double>(), 1e-6);
  EXPECT_EQ(j["turns"], t.metrics["turns"]);
  EXPECT_GT(j["controller"]["travels"].get<int>(), 0);
  EXPECT_EQ(j["reason"], "coverage complete");  // the trial's summary beside them

  // The trial's log against a composite of its run (drawn from its truth, as a video's
  // would be): the log's odometry, placed at the arena's start, sweeps the floor the
  // composite covers. The log cut to its first third (a run killed early, given with
  // the whole run's composite) does not.
  const fs::path dir = fs::temp_directory_path() / "topocover_khepera_cli_box";
  auto m = Topocover("metrics --truth " + (dir / "truth.csv").string() + " --arena " +
                         arena.string() + " --out " + (dir / "metrics").string(),
                     false);
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const std::string composite = (dir / "metrics" / "path_composite.png").string();
  m = Topocover("metrics --composite " + composite + " --log " +
                    (dir / "trial.jsonl").string() + " --arena " + arena.string() +
                    " --json",
                false);
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const nlohmann::json same = nlohmann::json::parse(m.out);
  EXPECT_EQ(same["log_check"], "composite");
  std::printf("the log's sweep on the composite %.4f, the composite on its sweep %.4f\n",
              same["log_agreement"]["sweep_on_composite"].get<double>(),
              same["log_agreement"]["composite_on_sweep"].get<double>());
  EXPECT_GE(same["log_agreement"]["sweep_on_composite"].get<double>(), 0.97);
  EXPECT_GE(same["log_agreement"]["composite_on_sweep"].get<double>(), 0.97);
  const std::vector<nlohmann::json> lines = ReadLog(dir / "trial.jsonl");
  const fs::path cut = dir / "first_third.jsonl";
  {
    std::ofstream out(cut);
    for (std::size_t k = 0; k < lines.size() / 3; ++k) out << lines[k].dump() << "\n";
  }
  m = Topocover("metrics --composite " + composite + " --log " + cut.string() +
                " --arena " + arena.string());
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.out.find("do not cover the same floor"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find(cut.string()), std::string::npos) << m.out;
}

TEST(KheperaTrial, TheSameTrialGivesTheSameNumbersOnABusyHost) {
  // Once on a quiet host, once beside two processes that keep both cores busy: the
  // truth byte for byte, and the metrics.
  const Trial quiet = RunTrial("same_quiet", kArenas / "khepera_box_cylinder.env", "");
  std::vector<pid_t> hogs;
  for (int k = 0; k < 2; ++k) {
    const pid_t pid = fork();
    if (pid == 0) {
      volatile unsigned long n = 0;
      for (;;) n = n + 1;
    }
    hogs.push_back(pid);
  }
  const Trial busy = RunTrial("same_busy", kArenas / "khepera_box_cylinder.env", "");
  for (pid_t pid : hogs) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  ExpectCompleteTrial(busy);
  const std::string a = ReadFile(fs::temp_directory_path() /
                                 "topocover_khepera_cli_same_quiet" / "truth.csv");
  const std::string b = ReadFile(fs::temp_directory_path() /
                                 "topocover_khepera_cli_same_busy" / "truth.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "the truths differ";
  EXPECT_EQ(quiet.metrics.dump(), busy.metrics.dump());
  EXPECT_EQ(quiet.summary["commands"], busy.summary["commands"]);
}

TEST(KheperaTrial, TheEmbeddedArenaInWallClockTime) {
  // The wall-clock mode (hardware-in-the-loop realism): its numbers move with the
  // host's load, so a band: measured C 0.9163, L 1.2600 (in virtual time 0.9149 and
  // 1.2609).
  const Trial t = RunTrial("box_wall", kArenas / "khepera_box_cylinder.env", "", "",
                           "0.05", Clock::kWall);
  ExpectCompleteTrial(t);
  EXPECT_GE(t.metrics["C"].get<double>(), 0.88);
  EXPECT_LE(t.metrics["L"].get<double>(), 1.30);
}

TEST(KheperaTrial, TwoRoomsAndADoor) {
  // The room beyond the door starts 70 mm from the dividing wall: its first strip
  // follows the wall and is driven back along it.
  const Trial t = RunTrial("rooms", kArenas / "khepera_two_rooms.env", "");
  ExpectRecorded(t, 0.9264, 1.2611);
  EXPECT_GT(t.summary["wall_follows"].get<long long>(), 0);
  EXPECT_GT(t.summary["band_passes"].get<long long>(), 0);
}

TEST(KheperaTrial, AnLShapedArena) {
  ExpectRecorded(RunTrial("lshape", kArenas / "khepera_l_shape.env", ""), 0.9310, 1.1536);
}

TEST(KheperaTrial, FourPillars) {
  const Trial t = RunTrial("pillars", kArenas / "khepera_pillars.env", "");
  ExpectRecorded(t, 0.8851, 1.2829);
  // Each contact placed against the arena by scripts/explain-contacts.py is the
  // driver's stop (a front-half sensor saturated, about 7 mm from a surface) by a
  // surface the sensors read, not a wall nobody saw (docs/khepera.md, "Contacts").
  const fs::path script =
      fs::path(TOPOCOVER_DATASETS_DIR).parent_path() / "scripts" / "explain-contacts.py";
  const std::string command = "python3 " + script.string() + " " +
                              (t.dir / "trial.jsonl").string() + " " +
                              (kArenas / "khepera_pillars.env").string();
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  ASSERT_EQ(pclose(pipe), 0) << out;
  std::istringstream rows(out);
  std::string row;
  long long contacts = 0;
  while (std::getline(rows, row)) {
    if (row.rfind("| ", 0) != 0 || row.find("---") != std::string::npos ||
        row.find("step") != std::string::npos)
      continue;
    std::vector<std::string> cells;
    std::istringstream fields(row);
    for (std::string f; std::getline(fields, f, '|');) cells.push_back(f);
    ASSERT_GE(cells.size(), 9u) << row;
    const double clearance = std::stod(cells[6]);
    EXPECT_GE(clearance, 0.0) << row;
    EXPECT_LE(clearance, 12.0) << row;
    EXPECT_EQ(cells[8].find("none"), std::string::npos) << row;
    ++contacts;
  }
  EXPECT_EQ(contacts, t.summary["contacts"].get<long long>()) << out;

  // The same trial as a family of one (--family DIR: DIR/arena_SEED/...): its summary
  // counts each contact, each with a reading and within 12 mm of a surface.
  const fs::path family = t.dir / "family";
  fs::create_directories(family / "arena_1");
  fs::copy_file(t.dir / "trial.jsonl", family / "arena_1" / "trial.jsonl",
                fs::copy_options::overwrite_existing);
  fs::copy_file(kArenas / "khepera_pillars.env", family / "arena_1" / "arena.env",
                fs::copy_options::overwrite_existing);
  pipe =
      popen(("python3 " + script.string() + " --family " + family.string()).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  out.clear();
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  ASSERT_EQ(pclose(pipe), 0) << out;
  const std::string n = std::to_string(contacts);
  EXPECT_NE(out.find("1 arenas: " + n + " contacts, " + n + " with a reading, " + n +
                     " within 12 mm of a surface"),
            std::string::npos)
      << out;
}

TEST(KheperaTrial, CompletesThroughDroppedAndGarbledReplies) {
  // A lost reply costs the client's 20 ms deadline, in robot time too. That deadline
  // is wall-clock time in the client: on a busy host a reply that was not lost may
  // come after it, the client sends again, and the trial is another (measured under
  // a full parallel ctest: 1917 retries, C 0.9146, L 1.2616, against the recorded
  // 1911, 0.9147, 1.2618 on a quiet host). So its numbers are held near the
  // recorded ones, not to them.
  const Trial t = RunTrial("faults", kArenas / "khepera_box_cylinder.env",
                           "drop=0.02,garble=0.01,seed=3", "", "0.02");
  ExpectCompleteTrial(t);
  ASSERT_TRUE(t.metrics["L"].is_number());
  EXPECT_NEAR(t.metrics["C"].get<double>(), 0.9147, 0.002);
  EXPECT_NEAR(t.metrics["L"].get<double>(), 1.2618, 0.01);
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

TEST(KheperaTrial, SensorsStuckAtSaturationStopTheTrialWithAnError) {
  // From 3 s of robot time on, all eight proximity sensors read 1023: not "coverage
  // complete" but a fault, named, with the motors stopped.
  const Trial t =
      RunTrial("saturated", kArenas / "khepera_box_cylinder.env", "saturate=3");
  EXPECT_EQ(t.exit_code, 1);
  EXPECT_EQ(t.summary["type"], "end");
  EXPECT_NE(t.summary["reason"].get<std::string>().find("all eight proximity sensors"),
            std::string::npos)
      << t.summary.dump();
  EXPECT_EQ(t.summary["finished"], false);
  EXPECT_EQ(t.summary["motors_stopped"], true);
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
  // The gaps are lengths: a fraction of a millimetre is one (the refusal is the port's).
  const auto fraction =
      Topocover("khepera --port /nonexistent/tty --wall-gap 4.5 --approach-gap 1.5");
  EXPECT_EQ(fraction.exit_code, 2);
  EXPECT_EQ(fraction.out.find("not in range"), std::string::npos) << fraction.out;
  EXPECT_NE(fraction.out.find("/nonexistent/tty"), std::string::npos) << fraction.out;
  // An arena the odometry cannot be placed in is refused before the robot moves.
  const fs::path no_start = fs::temp_directory_path() / "topocover_khepera_no_start.env";
  {
    std::ifstream in(kArenas / "khepera_box_cylinder.env");
    std::ofstream out(no_start);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("start", 0) != 0) out << line << "\n";
  }
  const auto arena = Topocover("khepera --port /dev/null --arena " + no_start.string());
  EXPECT_EQ(arena.exit_code, 2);
  EXPECT_NE(arena.out.find("no start pose"), std::string::npos) << arena.out;
  EXPECT_EQ(Topocover("khepera --port /dev/null --arena /nonexistent.env").exit_code, 2);
  const auto approach = Topocover("khepera --port /dev/null --approach-gap 25");
  EXPECT_EQ(approach.exit_code, 2);
  EXPECT_NE(approach.out.find("--approach-gap"), std::string::npos) << approach.out;
  // The emulator's truth must be writable before the world starts.
  const auto truth =
      Topocover("emulate --arena " + (kArenas / "khepera_box_cylinder.env").string() +
                " --lockstep --truth /nonexistent/dir/truth.csv");
  EXPECT_EQ(truth.exit_code, 2);
  EXPECT_NE(truth.out.find("/nonexistent/dir/truth.csv: cannot write the truth file"),
            std::string::npos)
      << truth.out;
}

}  // namespace
