// topocover khepera: a coverage trial with the topological controller on a Khepera
// behind a serial port (a real one, or `topocover emulate`'s pty).
#include "topocover/core/json_text.h"
#include "topocover/vision/image_file.h"

#include "arena_flags.h"
#include "cli.h"
#include "khepera_trial.h"
#include "progress.h"
#include "run_json.h"
#include "trial_monitor.h"
#include <opencv2/imgcodecs.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace topocover::cli {
namespace {

std::atomic<bool> g_cancel{false};
std::atomic<int> g_signal{0};
void OnSignal(int sig) {
  g_signal = sig;
  g_cancel = true;
}

struct KheperaArgs {
  KheperaTrialOptions trial;
  std::string log;
  bool json = false;
  std::string out_dir;
  ArenaFlags arena;  // optional: the run's metrics from the odometry on its floor
  std::optional<int> monitor_port;  // the live monitor's (0: any free port)
};

int RunKhepera(KheperaArgs a) {
  auto fail = [](int code, const std::string& m) {
    std::cerr << "topocover khepera: " << m << "\n";
    return code;
  };
  KheperaTrialOptions& o = a.trial;
  // --approach creeps up to round obstacles too; a bypass needs the approach.
  o.motion.approach_round_obstacles = o.motion.approach_obstacles;
  o.motion.bypass_obstacles = o.motion.bypass_obstacles && o.motion.approach_obstacles;
  o.keep_record = !a.out_dir.empty();
  if (std::string why; !o.IsValid(&why)) return fail(kExitBadInput, why);
  // The arena is read before the trial: a bad file is found before the robot moves.
  std::optional<ArenaFloor> arena;
  if (!a.arena.file.empty()) {
    Result<ArenaFloor> f = ArenaFloorFrom(a.arena, o.robot.body_diameter_mm);
    if (!f) return fail(kExitBadInput, "--arena: " + f.error().ToString());
    if (!f->arena.start) {
      return fail(kExitBadInput, "--arena: " + a.arena.file +
                                     ": names no start pose, so the trial's odometry "
                                     "cannot be placed on its floor");
    }
    arena = std::move(*f);
  }
  khepera::TrialLogWriter log;
  if (Status s = log.Open(a.log); !s)
    return fail(kExitBadInput, "--log: " + s.error().ToString());
  Result<std::unique_ptr<khepera::SerialTransport>> transport =
      khepera::SerialTransport::Open(o.port, o.serial);
  if (!transport) return fail(kExitBadInput, "--port: " + transport.error().ToString());
  // The live monitor: its server on a thread of its own; the trial only publishes.
  TrialMonitor monitor;
  std::unique_ptr<LocalServer> server;
  std::thread serving;
  if (a.monitor_port) {
    LocalServerOptions so;
    so.port = *a.monitor_port;
    Result<std::unique_ptr<LocalServer>> s =
        LocalServer::Listen(so, MonitorHandler(monitor));
    if (!s) return fail(kExitBadInput, "--monitor-port: " + s.error().ToString());
    server = std::move(*s);
    std::cerr << "topocover khepera: monitor on http://127.0.0.1:" << server->port()
              << "/" << std::endl;
    serving = std::thread([&server] { server->Run(/*stop_on_signals=*/false); });
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const bool tty = ProgressShown();
  Result<KheperaTrialResult> trial = RunKheperaTrial(
      o, **transport, log, &g_cancel,
      [] { return g_signal == SIGTERM ? "stopped by SIGTERM" : "stopped by SIGINT"; },
      [tty](const KheperaTrialProgress& p) {
        if (tty) std::cerr << "\r" << p.Line();
      },
      a.monitor_port ? &monitor : nullptr);
  if (tty) std::cerr << "\n";
  if (server) {
    // Long enough for the pages open to get the final state, then the server stops.
    std::this_thread::sleep_for(
        std::chrono::duration<double>(2.5 * kMonitorEventInterval));
    server->Stop();
    serving.join();
  }
  if (!trial) return fail(kExitFailure, trial.error().ToString());
  const KheperaTrialSummary& summary = trial->summary;
  nlohmann::json json = summary.ToJson();
  std::string report = summary.BriefReport();
  int code = summary.finished ? kExitOk : kExitFailure;
  cv::Mat heat_map;
  if (arena) {
    const double dx =
        o.controller.strip_step > 0 ? o.controller.strip_step : o.robot.body_diameter_mm;
    Result<OdometryMetrics> m = OdometryRunMetrics(trial->odometry, *arena, a.arena.file,
                                                   o.robot.body_diameter_mm, dx);
    if (m) {
      const nlohmann::json& j = m->json;
      json.update(j);
      heat_map = m->heat_map;
      report += fmt::format(
          "  from the odometry     C {:.2f}%  L {}\n", 100 * j["C"].get<double>(),
          j["L"].is_number() ? fmt::format("{:.3f}", j["L"].get<double>()) : "n/a");
    } else {
      std::cerr << "topocover khepera: --arena: " << m.error().ToString() << "\n";
      code = kExitBadInput;
    }
  }
  if (trial->record) {
    trial->record->summary.update(json);
    std::vector<report::ImageFigure> figures;
    if (!heat_map.empty()) {
      // The floor as the odometry says it was covered, beside the belief.
      std::vector<std::uint8_t> png;
      cv::imencode(".png", heat_map, png);
      const std::string file =
          (std::filesystem::path(a.out_dir) / "heat_map.png").string();
      std::filesystem::create_directories(a.out_dir);
      if (Status w = WriteImageFile(file, heat_map); !w)
        std::cerr << "topocover khepera: --out: " << w.error().ToString() << "\n";
      figures.push_back(
          {"heat-map",
           report::DataUri("image/png", png),
           "the floor covered, from the odometry",
           "The arena's floor (north up) as the robot's odometry says it was covered: "
           "passes 1 to 8 and more on viridis, the coverable floor never covered red, "
           "floor the body cannot reach light grey (an estimate: it holds the "
           "odometry's drift)",
           {},
           "heat_map.png"});
    }
    if (Status s = WriteRunFolder(a.out_dir, *trial->record, figures); !s)
      std::cerr << "topocover khepera: --out: " << s.error().ToString() << "\n";
  }
  std::cout << (a.json ? JsonText(json, 2) + "\n" : report);
  return code;
}

}  // namespace

Runner AddKheperaCommand(CLI::App& app) {
  auto a = std::make_shared<KheperaArgs>();
  KheperaTrialOptions& o = a->trial;
  CLI::App* cmd = app.add_subcommand(
      "khepera",
      "Run a coverage trial with the topological controller on a Khepera behind a serial "
      "port (or `topocover emulate`'s pty)");
  cmd->add_option("--port", o.port,
                  "Serial port, e.g. /dev/ttyUSB0 or the emulator's pty")
      ->required();
  cmd->add_option("--baud", o.serial.baud, "Baud rate (8N2)")
      ->capture_default_str()
      ->check(CLI::IsMember({9600, 19200, 38400, 57600, 115200}));
  cmd->add_option("--timeout", o.serial.timeout_s, "Deadline for one reply, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--retries", o.serial.retries, "Further attempts after a timeout")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  cmd->add_option("--log", a->log,
                  "JSON-lines log of every exchange, sensor sample and state change");
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->add_option("--strip-step", o.controller.strip_step,
                  "Distance between strips, mm (0: the body diameter)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--clearance", o.controller.clearance_cells,
                  "Map cells of clearance kept from obstacles (the IR sensors see less "
                  "than one cell beyond the next)")
      ->capture_default_str()
      ->check(CLI::Range(0, 10));
  cmd->add_option("--range-tolerance", o.controller.range_tolerance,
                  "How far a reading may be from a cell's distance to name it, mm")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--free-views-to-clear", o.controller.free_views_to_clear,
                  "A map cell named an obstacle is free again once this many more "
                  "readings saw it free than named it from within their range, once "
                  "per cell; contacts stay (0: never)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--forward-speed", o.robot.forward_speed,
                  "Forward speed, pulses per 10 ms (8 mm/s each)")
      ->capture_default_str()
      ->check(CLI::Range(1, 127));
  cmd->add_option("--approach", o.motion.approach_obstacles,
                  "Creep up to obstacles seen ahead at strip ends (true/false)")
      ->capture_default_str();
  cmd->add_option("--approach-gap", o.motion.approach_gap,
                  "Gap left to a wall crept up to, mm (0 to 20; under about 7 mm by "
                  "odometry from a reading where the sensors still resolve distance)")
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  cmd->add_option("--bypass", o.motion.bypass_obstacles,
                  "Pass an obstacle that blocks a strip on one side of it, the strip "
                  "shifted half a step, rather than end the strip there (true/false; "
                  "with --approach)")
      ->capture_default_str();
  cmd->add_option("--join-walls", o.motion.join_along_walls,
                  "Reach the next strip along a wall the strip ends step back along, "
                  "driven straight along the line through the last two (true/false; "
                  "with --approach)")
      ->capture_default_str();
  cmd->add_option("--follow-walls", o.motion.follow_side_walls,
                  "Follow obstacles beside a strip with the side sensors, up to "
                  "--wall-gap of them (true/false)")
      ->capture_default_str();
  cmd->add_option("--band-passes", o.motion.band_passes,
                  "Drive back along the obstacle beside a strip where the side sensor "
                  "says the band between them is wider than a tenth of a strip step "
                  "(true/false; with --follow-walls)")
      ->capture_default_str();
  cmd->add_option("--wall-gap", o.motion.wall_gap,
                  "Gap kept between the body and a wall it follows, mm (0 to 45: the "
                  "side sensors see about 45 mm past the body)")
      ->check(CLI::Range(0.0, 45.0))
      ->capture_default_str();
  cmd->add_option("--max-steps", o.max_steps, "Safety cap on controller steps")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--monitor-port", a->monitor_port,
                  "Serve a live view of the trial on 127.0.0.1 at this port (0: any free "
                  "port; the URL is printed): map, pose, coverage so far, link health")
      ->check(CLI::Range(0, 65535));
  AddArenaFlags(cmd, &a->arena, /*required=*/false,
                "The arena the trial runs in (units mm, with its start pose): the run's "
                "C, L and C(t) from the robot's odometry placed on its floor");
  cmd->add_option("--out", a->out_dir,
                  "Folder for run.json and report.html: the run in the browser viewer "
                  "(the robot's belief, its map, the replay)");
  return [a]() { return RunKhepera(*a); };
}

}  // namespace topocover::cli
