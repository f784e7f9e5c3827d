// topocover emulate: a Khepera behind a pseudo-terminal, in an arena.
#include "topocover/environment/default_environment.h"
#include "topocover/environment/environment_format.h"
#include "topocover/khepera/emulator.h"
#include "topocover/khepera/khepera_arena.h"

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

struct EmulateArgs {
  std::string arena;
  std::string faults;
  std::uint64_t seed = 1;
  double duration_s = 0;  // 0: until a signal
  khepera::EmulatorOptions emulator;
};

int Fail(const std::string& m) {
  std::cerr << "topocover emulate: " << m << "\n";
  return kExitBadInput;
}

int RunEmulate(EmulateArgs a) {
  Result<Environment> env = a.arena.empty()
                                ? ParseEnvironment(DefaultKheperaArenaText(),
                                                   std::string(kDefaultKheperaArenaName))
                                : LoadEnvironmentFile(a.arena);
  if (!env) return Fail("--arena: " + env.error().ToString());
  Result<khepera::KheperaArena> arena = khepera::KheperaArenaFrom(*env);
  if (!arena) return Fail("--arena: " + arena.error().ToString());
  a.emulator.truth_origin = arena->origin_mm;
  if (!a.faults.empty()) {
    Result<khepera::FaultOptions> f = khepera::ParseFaults(a.faults);
    if (!f) return Fail("--faults: " + f.error().ToString());
    a.emulator.faults = *f;
  }
  khepera::KheperaModelOptions mo;
  mo.seed = a.seed;
  auto e = khepera::Emulator::Open(
      khepera::KheperaModel(std::move(arena->world), arena->start, mo), a.emulator);
  if (!e) return Fail(e.error().ToString());
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  (*e)->Start();
  fmt::print("{}\n", (*e)->slave_path());
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  while (!g_stop && (a.duration_s <= 0 || elapsed() <= a.duration_s))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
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
  cmd->add_option("--link", a->emulator.link, "A stable symlink to the pty");
  cmd->add_option("--baud", a->emulator.baud, "Baud rate (latency)")
      ->capture_default_str()
      ->check(CLI::IsMember({9600, 19200, 38400, 57600, 115200}));
  CLI::Option* speedup =
      cmd->add_option("--speedup", a->emulator.speedup, "Run the world N times faster")
          ->capture_default_str()
          ->check(CLI::Range(1e-6, 1000.0));
  cmd->add_option("--truth", a->emulator.truth_path,
                  "Write the true pose every 10 ms (CSV t_s,x_mm,y_mm,theta_rad; on the "
                  "floor, shifted by the arena's origin)");
  cmd->add_option("--seed", a->seed, "Sensor noise seed")
      ->capture_default_str()
      ->check(Seed());
  cmd->add_flag("--lockstep", a->emulator.lockstep,
                "Virtual time: the world advances only by what the exchanges cost in "
                "the robot's time (the same trial gives the same numbers on any host; "
                "not with --speedup)")
      ->excludes(speedup);
  cmd->add_option("--client-timeout", a->emulator.client_timeout_s,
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
