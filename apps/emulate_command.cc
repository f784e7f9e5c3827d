// topocover emulate: a Khepera behind a pseudo-terminal, in an arena.
#include "topocover/environment/arena.h"
#include "topocover/environment/environment_format.h"
#include "topocover/khepera/emulator.h"

#include "cli.h"
#include <fmt/core.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

namespace topocover::cli {
namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

// The embedded arena: 600 x 600 mm with a box and a cylinder, centred on the
// overhead-arena camera's floor origin (datasets/arenas/khepera_box_cylinder.env).
constexpr const char* kDefaultArena = R"(# topocover's embedded Khepera arena (mm)
units mm
size 600 600
origin -300 -300
line 150 380 260 380
line 260 380 260 450
line 260 450 150 450
line 150 450 150 380
circle 420 200 40
start 60 60 N
)";

struct EmulateArgs {
  std::string arena;
  std::string link;
  std::string truth;
  int baud = 9600;
  double speedup = 1.0;
  std::uint64_t seed = 1;
  double duration_s = 0;  // 0: until a signal
  bool lockstep = false;
  double client_timeout_s = 0.05;
  std::string faults;
};

// The arena in its own frame (the origin shifts only the truth written): every
// obstacle surface as a segment (thick walls as their bodies' sides), and the discs.
Result<khepera::KheperaWorld> WorldFrom(const Environment& env, Pose2d* start) {
  Environment local = env;
  local.origin.reset();
  Result<Arena> arena = ArenaFromEnvironment(local);
  if (!arena) return Error{"a Khepera arena needs 'units mm'", env.source, 1};
  khepera::KheperaWorld w;
  for (const ArenaWall& s : arena->SurfaceSegments()) w.walls.push_back({s.a_mm, s.b_mm});
  for (const ArenaDisc& d : arena->discs) w.discs.push_back({d.centre_mm, d.radius_mm});
  *start = arena->start.value_or(Pose2d{60, 60, HeadingAngle(Heading::kNorth)});
  return w;
}

int RunEmulate(const EmulateArgs& a) {
  Result<Environment> env = a.arena.empty()
                                ? ParseEnvironment(kDefaultArena, "embedded:arena")
                                : LoadEnvironmentFile(a.arena);
  if (!env) {
    std::cerr << "topocover emulate: " << env.error().ToString() << "\n";
    return kExitBadInput;
  }
  Pose2d start;
  Result<khepera::KheperaWorld> world = WorldFrom(*env, &start);
  if (!world) {
    std::cerr << "topocover emulate: " << world.error().ToString() << "\n";
    return kExitBadInput;
  }
  khepera::KheperaModelOptions mo;
  mo.seed = a.seed;
  khepera::EmulatorOptions eo;
  eo.baud = a.baud;
  eo.speedup = a.speedup;
  eo.lockstep = a.lockstep;
  eo.client_timeout_s = a.client_timeout_s;
  eo.link = a.link;
  eo.truth_path = a.truth;
  if (env->origin) eo.truth_origin = *env->origin;
  if (!a.faults.empty()) {
    Result<khepera::FaultOptions> f = khepera::ParseFaults(a.faults);
    if (!f) {
      std::cerr << "topocover emulate: " << f.error().ToString() << "\n";
      return kExitBadInput;
    }
    eo.faults = *f;
  }
  auto e =
      khepera::Emulator::Open(khepera::KheperaModel(std::move(*world), start, mo), eo);
  if (!e) {
    std::cerr << "topocover emulate: " << e.error().ToString() << "\n";
    return kExitBadInput;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  (*e)->Start();
  fmt::print("{}\n", (*e)->slave_path());
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (a.duration_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
            a.duration_s) {
      break;
    }
  }
  (*e)->Stop();
  std::cerr << "topocover emulate: " << (*e)->commands_handled() << " commands handled\n";
  return kExitOk;
}

}  // namespace

Runner AddEmulateCommand(CLI::App& app) {
  auto a = std::make_shared<EmulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "emulate", "A Khepera behind a pseudo-terminal; prints its path");
  cmd->add_option("--arena", a->arena,
                  "Arena environment (units mm); default: embedded 600 x 600 mm");
  cmd->add_option("--link", a->link, "A stable symlink to the pty");
  cmd->add_option("--baud", a->baud, "Baud rate (latency)")->capture_default_str();
  CLI::Option* speedup =
      cmd->add_option("--speedup", a->speedup, "Run the world N times faster")
          ->capture_default_str();
  cmd->add_option("--truth", a->truth,
                  "Write the true pose every 10 ms (CSV t_s,x_mm,y_mm,theta_rad; on the "
                  "floor, shifted by the arena's origin)");
  cmd->add_option("--seed", a->seed, "Sensor noise seed")->capture_default_str();
  cmd->add_flag("--lockstep", a->lockstep,
                "Virtual time: the world advances only by what the exchanges cost in "
                "the robot's time (the same trial gives the same numbers on any host; "
                "not with --speedup)")
      ->excludes(speedup);
  cmd->add_option("--client-timeout", a->client_timeout_s,
                  "With --lockstep: the robot time that passes when a reply is dropped "
                  "or stalled past the client's deadline, s")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 60.0));
  cmd->add_option(
      "--faults", a->faults,
      "Faults: drop=P,garble=P,stall=P:SECONDS,disconnect=T,seed=N (rates per reply, "
      "times in world seconds)");
  cmd->add_option("--duration", a->duration_s,
                  "Stop after this many wall-clock seconds (0: on a signal)")
      ->capture_default_str();
  return [a]() { return RunEmulate(*a); };
}

}  // namespace topocover::cli
