// topocover khepera: a coverage trial with the topological controller on a Khepera
// behind a serial port (a real one, or `topocover emulate`'s pty).
#include "topocover/controller/floor_motion.h"
#include "topocover/controller/run_loop.h"
#include "topocover/controller/topological_coverage.h"
#include "topocover/khepera/khepera_robot.h"
#include "topocover/khepera/serial_transport.h"
#include "topocover/khepera/trial_log.h"

#include "cli.h"
#include "report_html.h"
#include "run_json.h"
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>

namespace topocover::cli {
namespace {

std::atomic<bool> g_cancel{false};
std::atomic<int> g_signal{0};
void OnSignal(int sig) {
  g_signal = sig;
  g_cancel = true;
}

struct KheperaArgs {
  std::string port;
  int baud = 9600;
  // The longest reply, N at 9600 baud, takes about 52 ms: a lost one is noticed
  // (and the command sent again) before the robot has moved far.
  double timeout_s = 0.15;
  int retries = 5;  // at 3% lost replies, six losses in a row: about 1e-9
  std::string log;
  bool json = false;
  double strip_step_mm = 0;  // 0 = the body diameter
  int clearance_cells = 0;
  double range_tolerance_mm = 35;
  int free_views_to_clear = 1;
  int forward_speed = 5;
  long long max_steps = 20000;
  bool approach = true;
  double approach_gap_mm = 3;
  bool bypass = true;
  bool follow_walls = true;
  double wall_gap_mm = 8;
  std::string out_dir;
};

// What the trial records at each step: the controller's log lines into the trial
// log, the trace for the viewer, the progress line; and what stops it (a signal,
// the link lost).
class TrialObserver final : public RunObserver {
 public:
  TrialObserver(const TopologicalCoverage& controller, const khepera::KheperaRobot& robot,
                khepera::TrialLogWriter& log, std::function<double()> elapsed, double dx,
                bool keep_trace)
      : controller_(controller),
        robot_(robot),
        log_(log),
        elapsed_(std::move(elapsed)),
        dx_(dx),
        keep_trace_(keep_trace),
        tty_(isatty(STDERR_FILENO)) {
    Record(0);
  }

  void AfterStep(PlannerStatus) override {
    ++steps_;
    Record(steps_);
    for (; logged_ < controller_.log().size(); ++logged_) {
      const ControllerLogEntry& e = controller_.log()[logged_];
      log_.Write(khepera::TrialLogWriter::State(elapsed_(), e.step, ToString(e.state),
                                                ToString(e.behaviour), e.note));
    }
    if (tty_ && elapsed_() - last_progress_ >= 1.0) {
      last_progress_ = elapsed_();
      std::cerr << fmt::format("\r{:7.1f} s  {:8.0f} mm  step {:5d}  {} / {}      ",
                               last_progress_, robot_.encoder_distance_mm(), steps_,
                               controller_.State(), controller_.Behaviour());
    }
  }
  std::string StopReason() const override {
    if (!g_cancel && !robot_.link_error()) return {};
    if (g_cancel) return g_signal == SIGTERM ? "stopped by SIGTERM" : "stopped by SIGINT";
    return "link error: " + robot_.link_error()->ToString();
  }

  const std::vector<TraceEntry>& trace() const { return trace_; }
  bool tty() const { return tty_; }

 private:
  void Record(long long step) {
    if (!keep_trace_) return;
    const Pose2d p = robot_.Odometry();
    const long q = std::lround(p.theta / (std::numbers::pi / 2));
    trace_.push_back({step,
                      {static_cast<int>(std::lround(p.x / dx_)),
                       static_cast<int>(std::lround(p.y / dx_))},
                      static_cast<int>(((q % 4) + 4) % 4),
                      std::string(controller_.State()),
                      std::string(controller_.Behaviour())});
  }

  const TopologicalCoverage& controller_;
  const khepera::KheperaRobot& robot_;
  khepera::TrialLogWriter& log_;
  std::function<double()> elapsed_;
  double dx_;
  bool keep_trace_, tty_;
  std::vector<TraceEntry> trace_;
  std::size_t logged_ = 0;
  long long steps_ = 0;
  double last_progress_ = 0;
};

int RunKhepera(const KheperaArgs& a) {
  auto fail = [](int code, const std::string& m) {
    std::cerr << "topocover khepera: " << m << "\n";
    return code;
  };
  khepera::SerialOptions so;
  so.baud = a.baud;
  so.timeout_s = a.timeout_s;
  so.retries = a.retries;
  std::string why;
  if (!so.IsValid(&why)) return fail(kExitBadInput, why);
  TopologicalCoverageOptions co;
  co.strip_step = a.strip_step_mm;
  co.clearance_cells = a.clearance_cells;
  co.range_tolerance = a.range_tolerance_mm;
  co.free_views_to_clear = a.free_views_to_clear;
  co.continue_after_bump = true;
  if (!co.IsValid(&why)) return fail(kExitBadInput, why);
  FloorMotionOptions fo;
  fo.approach_obstacles = a.approach;
  fo.approach_gap = a.approach_gap_mm;
  fo.approach_round_obstacles = a.approach;
  fo.bypass_obstacles = a.approach && a.bypass;
  fo.follow_side_walls = a.follow_walls;
  fo.wall_gap = a.wall_gap_mm;
  if (!fo.IsValid(&why)) return fail(kExitBadInput, why);
  khepera::KheperaRobotOptions ro;
  ro.forward_speed = a.forward_speed;
  if (!ro.IsValid(&why)) return fail(kExitBadInput, "--forward-speed: " + why);
  if (a.max_steps < 1) return fail(kExitBadInput, "--max-steps must be at least 1");

  khepera::TrialLogWriter log;
  if (Status s = log.Open(a.log); !s) return fail(kExitBadInput, s.error().ToString());
  Result<std::unique_ptr<khepera::SerialTransport>> transport =
      khepera::SerialTransport::Open(a.port, so);
  if (!transport) return fail(kExitBadInput, transport.error().ToString());
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  log.Write({{"type", "start"},
             {"port", a.port},
             {"baud", a.baud},
             {"strip_step_mm", a.strip_step_mm},
             {"clearance_cells", a.clearance_cells},
             {"range_tolerance_mm", a.range_tolerance_mm},
             {"free_views_to_clear", a.free_views_to_clear}});
  (*transport)->SetObserver([&](const khepera::ExchangeRecord& r) {
    log.Write(khepera::TrialLogWriter::Exchange(r));
  });

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  Result<std::unique_ptr<khepera::KheperaRobot>> connected =
      khepera::KheperaRobot::Connect(transport->get(), ro);
  if (!connected) {
    log.Write(
        {{"type", "end"}, {"reason", khepera::Printable(connected.error().ToString())}});
    return fail(kExitFailure,
                "cannot talk to the robot: " + connected.error().ToString());
  }
  khepera::KheperaRobot& robot = **connected;
  robot.SetCancelFlag(&g_cancel);
  robot.SetSampleObserver([&](const khepera::KheperaRobot::SensorSample& s) {
    log.Write(khepera::TrialLogWriter::Sample(elapsed(), s));
  });

  auto floor_motion = std::make_unique<FloorMotion>(fo);
  const FloorMotion& motion = *floor_motion;
  TopologicalCoverage controller(co, std::move(floor_motion));
  const double dx = a.strip_step_mm > 0 ? a.strip_step_mm : ro.body_diameter_mm;
  TrialObserver observer(controller, robot, log, elapsed, dx, !a.out_dir.empty());
  RunLoopOptions loop;
  loop.max_steps = a.max_steps;
  const RunLoopResult end = RunPlanner(controller, robot, loop, observer);
  const bool finished = end.end == RunEnd::kFinished;
  const long long steps = end.calls;
  std::string reason;
  switch (end.end) {
    case RunEnd::kFinished:
      reason = "coverage complete";
      break;
    case RunEnd::kFailed:
      reason = "controller failed: " + end.reason;
      break;
    case RunEnd::kBudget:
    case RunEnd::kCallLimit:
      reason = "the step budget of " + std::to_string(a.max_steps) + " ended the run";
      break;
    case RunEnd::kStopped:
      reason = end.reason;
      break;
  }
  const std::vector<TraceEntry>& trace = observer.trace();
  const bool tty = observer.tty();
  if (tty) std::cerr << "\n";
  // Whatever ended the run, the motors stop (the link may be gone: then it fails).
  const Status stopped = robot.Stop();
  const khepera::TransportStats& ts = (*transport)->stats();
  const double duration = elapsed();
  nlohmann::json summary = {
      {"type", "end"},
      {"reason", reason},
      {"finished", finished},
      {"motors_stopped", stopped.ok()},
      {"steps", steps},
      {"encoder_path_mm", robot.encoder_distance_mm()},
      {"duration_s", duration},
      {"commands", ts.commands},
      {"retries", ts.retries},
      {"timeouts", ts.timeouts},
      {"dropped_lines", ts.dropped_lines},
      {"malformed_replies", robot.malformed_replies()},
      {"suspicious_encoder_reads", robot.suspicious_counts()},
      {"contacts", controller.summary().contacts + motion.summary().contacts},
      {"approaches", motion.summary().approaches},
      {"wall_follows", motion.summary().wall_follows},
      {"band_passes", motion.summary().band_passes},
      {"bypasses", motion.summary().bypasses},
      {"bypasses_abandoned", motion.summary().bypasses_abandoned},
      {"obstacles_cleared",
       controller.belief() ? controller.belief()->cleared_obstacles() : 0},
      {"state", std::string(controller.State())},
      {"map_nodes", controller.map().NodeCount()},
      {"map_edges", controller.map().EdgeCount()}};
  summary["reason"] = khepera::Printable(reason);
  log.Write(summary);
  summary.erase("type");
  if (!a.out_dir.empty() && controller.belief()) {
    if (Status s = WriteRunFolder(a.out_dir, BeliefRunRecord(controller, trace, a.port));
        !s) {
      std::cerr << "topocover khepera: --out: " << s.error().ToString() << "\n";
    }
  }
  if (a.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    fmt::print("topocover khepera: {}\n", reason);
    fmt::print("  encoder path ||Pa||   {:9.1f} mm\n", robot.encoder_distance_mm());
    fmt::print("  duration              {:9.1f} s\n", duration);
    fmt::print("  steps                 {:9d}\n", steps);
    fmt::print("  commands / retries / timeouts  {} / {} / {}\n", ts.commands, ts.retries,
               ts.timeouts);
    fmt::print("  motors                {}\n",
               stopped.ok() ? "stopped (D,0,0)" : "NOT confirmed stopped");
  }
  return finished ? kExitOk : kExitFailure;
}

}  // namespace

Runner AddKheperaCommand(CLI::App& app) {
  auto a = std::make_shared<KheperaArgs>();
  CLI::App* cmd = app.add_subcommand(
      "khepera",
      "Run a coverage trial with the topological controller on a Khepera behind a serial "
      "port (or `topocover emulate`'s pty)");
  cmd->add_option("--port", a->port,
                  "Serial port, e.g. /dev/ttyUSB0 or the emulator's pty")
      ->required();
  cmd->add_option("--baud", a->baud, "Baud rate (8N2)")->capture_default_str();
  cmd->add_option("--timeout", a->timeout_s, "Deadline for one reply, s")
      ->capture_default_str();
  cmd->add_option("--retries", a->retries, "Further attempts after a timeout")
      ->capture_default_str();
  cmd->add_option("--log", a->log,
                  "JSON-lines log of every exchange, sensor sample and state change");
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->add_option("--strip-step", a->strip_step_mm,
                  "Distance between strips, mm (0: the body diameter)")
      ->capture_default_str();
  cmd->add_option("--clearance", a->clearance_cells,
                  "Map cells of clearance kept from obstacles (the IR sensors see less "
                  "than one cell beyond the next)")
      ->capture_default_str();
  cmd->add_option("--range-tolerance", a->range_tolerance_mm,
                  "How far a reading may be from a cell's distance to name it, mm")
      ->capture_default_str();
  cmd->add_option("--free-views-to-clear", a->free_views_to_clear,
                  "A map cell named an obstacle is free again once this many more "
                  "readings saw it free than named it from within their range, once "
                  "per cell; contacts stay (0: never)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--forward-speed", a->forward_speed,
                  "Forward speed, pulses per 10 ms (8 mm/s each)")
      ->capture_default_str();
  cmd->add_option("--approach", a->approach,
                  "Creep up to obstacles seen ahead at strip ends (true/false)")
      ->capture_default_str();
  cmd->add_option("--approach-gap", a->approach_gap_mm,
                  "Gap left to a wall crept up to, mm (0 to 20; under about 7 mm by "
                  "odometry from a reading where the sensors still resolve distance)")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  cmd->add_option("--bypass", a->bypass,
                  "Pass an obstacle that blocks a strip on one side of it, the strip "
                  "shifted half a step, rather than end the strip there (true/false; "
                  "with --approach)")
      ->capture_default_str();
  cmd->add_option("--follow-walls", a->follow_walls,
                  "Follow obstacles beside a strip with the side sensors, up to "
                  "--wall-gap of them (true/false)")
      ->capture_default_str();
  cmd->add_option("--wall-gap", a->wall_gap_mm,
                  "Gap kept between the body and a wall it follows, mm (0 to 45: the "
                  "side sensors see about 45 mm past the body)")
      ->check(CLI::Range(0, 45))
      ->capture_default_str();
  cmd->add_option("--max-steps", a->max_steps, "Safety cap on controller steps")
      ->capture_default_str();
  cmd->add_option("--out", a->out_dir,
                  "Folder for run.json and report.html: the run in the browser viewer "
                  "(the robot's belief, its map, the replay)");
  return [a]() { return RunKhepera(*a); };
}

}  // namespace topocover::cli
