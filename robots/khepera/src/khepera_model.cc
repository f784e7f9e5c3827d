#include "topocover/khepera/khepera_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace topocover::khepera {
namespace {

// A reply line: the letter, comma-separated values, CR LF.
std::string Line(char letter, const std::vector<long>& values) {
  std::ostringstream out;
  out << letter;
  for (long v : values) out << ',' << v;
  out << "\r\n";
  return out.str();
}

}  // namespace

KheperaWorld BoxWorld(double w, double h) {
  KheperaWorld world;
  world.walls = {{{0, 0}, {w, 0}}, {{w, 0}, {w, h}}, {{w, h}, {0, h}}, {{0, h}, {0, 0}}};
  return world;
}

bool KheperaModelOptions::IsValid(std::string* error) const {
  if (!(mm_per_pulse > 0) || !(wheel_base_mm > 0) || !(body_radius_mm > 0) ||
      !(ir_noise >= 0)) {
    if (error) *error = "Khepera model options must be positive";
    return false;
  }
  return true;
}

KheperaModel::KheperaModel(KheperaWorld world, Pose2d start, const KheperaModelOptions& o)
    : world_(std::move(world)),
      pose_(start),
      options_(o),
      infrared_([&o] {
        floorsim::InfraredOptions ir;
        ir.noise = o.ir_noise;
        return ir;
      }()),
      rng_(o.seed) {}

std::int32_t KheperaModel::Wrap(double pulses) {
  const auto v = static_cast<std::int64_t>(std::llround(pulses));
  return static_cast<std::int32_t>(
      static_cast<std::uint32_t>(static_cast<std::uint64_t>(v)));
}

bool KheperaModel::Collides(const Point2d& c) const {
  return floorsim::Collides(world_, c, options_.body_radius_mm);
}

std::array<int, 8> KheperaModel::ReadSensors() {
  return infrared_.Raw(world_, pose_, rng_);
}

void KheperaModel::Tick() {
  ++ticks_;
  for (int w = 0; w < 2; ++w) {
    double step;
    if (position_mode_) {
      // Trapezoid: accelerate by acc / 256 pulses per 10 ms each tick up to the
      // profile's maximum speed, and brake so as to stop on the target.
      const double acc = acc_[w] / 256.0;
      const double left = target_pos_[w] - pos_[w];
      double want = std::copysign(
          std::min<double>(max_speed_[w], std::sqrt(2.0 * acc * std::abs(left))), left);
      if (std::abs(left) < 0.5) want = 0;
      speed_[w] = std::clamp(want, speed_[w] - acc, speed_[w] + acc);
      step = std::abs(speed_[w]) > std::abs(left) ? left : speed_[w];
    } else {
      speed_[w] = target_speed_[w];
      step = speed_[w];
    }
    pos_[w] += step;
    last_step_[w] = step;
  }
  // Differential drive: the wheels' travel moves the body unless it would collide;
  // then the body stays and the wheels slip (the encoders still count).
  const double dl = last_step_[0] * options_.mm_per_pulse,
               dr = last_step_[1] * options_.mm_per_pulse;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / options_.wheel_base_mm;
  const double mid = pose_.theta + 0.5 * dth;
  const Point2d next{pose_.x + ds * std::cos(mid), pose_.y + ds * std::sin(mid)};
  if (Collides(next) && ds != 0) {
    contact_ = true;
    pose_.theta = WrapAngle(pose_.theta + dth);
  } else {
    contact_ = false;
    pose_ = {next.x, next.y, WrapAngle(pose_.theta + dth)};
  }
}

std::string KheperaModel::Handle(std::string_view line) {
  Result<Command> c = ParseCommand(line);
  if (!c) return "z,Protocol error\r\n";
  const auto& a = c->args;
  auto n = [&](std::size_t k) { return a.size() == k; };
  switch (c->letter) {
    case 'B':
      return "b,5.02,5.01\r\n";
    case 'C':
      if (!n(2)) break;
      position_mode_ = true;
      target_pos_ = {static_cast<double>(a[0]), static_cast<double>(a[1])};
      return "c\r\n";
    case 'D':
      if (!n(2) || std::abs(a[0]) > kMaxSpeed || std::abs(a[1]) > kMaxSpeed) break;
      position_mode_ = false;
      target_speed_ = {static_cast<double>(a[0]), static_cast<double>(a[1])};
      speed_ = target_speed_;
      return "d\r\n";
    case 'E':
      if (!n(0)) break;
      return Line('e', {std::lround(last_step_[0]), std::lround(last_step_[1])});
    case 'G':
      if (!n(2)) break;
      pos_ = {static_cast<double>(a[0]), static_cast<double>(a[1])};
      if (position_mode_) target_pos_ = pos_;
      return "g\r\n";
    case 'H':
      if (!n(0)) break;
      return Line('h', {Wrap(pos_[0]), Wrap(pos_[1])});
    case 'J':
      if (!n(4)) break;
      max_speed_ = {static_cast<int>(a[0]), static_cast<int>(a[2])};
      acc_ = {static_cast<int>(a[1]), static_cast<int>(a[3])};
      return "j\r\n";
    case 'K': {
      if (!n(0)) break;
      // Per wheel: on target (1) or not, mode (0 position, 1 speed), error sign.
      const bool l_done = !position_mode_ || std::abs(target_pos_[0] - pos_[0]) < 0.5;
      const bool r_done = !position_mode_ || std::abs(target_pos_[1] - pos_[1]) < 0.5;
      const int mode = position_mode_ ? 0 : 1;
      return Line('k', {l_done, mode, 0, r_done, mode, 0});
    }
    case 'L':
      if (!n(2)) break;
      return "l\r\n";
    case 'N': {
      if (!n(0)) break;
      const std::array<int, 8> v = ReadSensors();
      return Line('n', std::vector<long>(v.begin(), v.end()));
    }
    default:
      break;
  }
  return "z,Protocol error\r\n";
}

}  // namespace topocover::khepera
