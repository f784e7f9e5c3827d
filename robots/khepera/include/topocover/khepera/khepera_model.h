// A simulated Khepera I behind its serial protocol, for the emulator: differential
// drive integrated every 10 ms, speeds in pulses per 10 ms, the C command's
// trapezoidal profile set by J, 32-bit encoder counters, the 8 infra-red sensors at
// their real positions and headings with the response curve and multiplicative
// noise, and contact: the body stops at walls while the wheels may slip, so the
// encoders can count more than the body moved (reference section 6).
#pragma once

#include "topocover/core/geometry.h"
#include "topocover/floorsim/floor_world.h"
#include "topocover/floorsim/infrared_model.h"
#include "topocover/khepera/protocol.h"

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace topocover::khepera {

// The world in millimetres: wall segments and discs (the arena's outline included),
// the continuous floor's (floorsim).
using floorsim::Disc;
using floorsim::Segment;
using KheperaWorld = floorsim::FloorWorld;

// A rectangular arena of `width_mm` x `height_mm` with its south-west corner at the
// origin: its four walls.
KheperaWorld BoxWorld(double width_mm, double height_mm);

struct KheperaModelOptions {
  double mm_per_pulse = 0.08;
  double wheel_base_mm = 52.7;
  double body_radius_mm = 27.5;
  // Multiplicative sensor noise: each reading times (1 + N(0, sigma)).
  double ir_noise = 0.05;
  std::uint64_t seed = 1;
  bool IsValid(std::string* error) const;
};

class KheperaModel {
 public:
  KheperaModel(KheperaWorld world, Pose2d start_in_world,
               const KheperaModelOptions& options = {});

  // Handles one command line; returns the reply line (CR LF ended), or an error
  // line for an unknown or malformed command.
  std::string Handle(std::string_view line);
  // Advances the world by 10 ms.
  void Tick();

  Pose2d pose() const { return pose_; }
  double time_s() const { return ticks_ * 0.01; }
  std::array<std::int32_t, 2> counters() const { return {Wrap(pos_[0]), Wrap(pos_[1])}; }
  std::array<int, 8> ReadSensors();
  bool in_contact() const { return contact_; }

  // Sensor mounting and response curve: the shared infra-red model's.
  static const std::array<Pose2d, 8>& SensorPoses() {
    return floorsim::InfraredModel::SensorPoses();
  }
  static double Response(double distance_mm) {
    return floorsim::InfraredModel::Response(distance_mm);
  }

 private:
  static std::int32_t Wrap(double pulses);
  bool Collides(const Point2d& centre) const;

  KheperaWorld world_;
  Pose2d pose_;
  KheperaModelOptions options_;
  floorsim::InfraredModel infrared_;
  std::mt19937_64 rng_;
  long long ticks_ = 0;
  // Per wheel: position counter (pulses, unwrapped), current speed (pulses / 10 ms).
  std::array<double, 2> pos_{0, 0};
  std::array<double, 2> speed_{0, 0};
  // Speed mode target, or position mode target.
  std::array<double, 2> target_speed_{0, 0};
  bool position_mode_ = false;
  std::array<double, 2> target_pos_{0, 0};
  std::array<int, 2> max_speed_{20, 20}, acc_{64, 64};
  std::array<double, 2> last_step_{0, 0};  // pulses moved in the last tick
  bool contact_ = false;
};

}  // namespace topocover::khepera
