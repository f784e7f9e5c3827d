#include "topocover/khepera/khepera_robot.h"

#include "topocover/khepera/khepera_model.h"
#include "topocover/khepera/protocol.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

namespace topocover::khepera {

bool KheperaRobotOptions::IsValid(std::string* error) const {
  if (!(mm_per_pulse > 0) || !(wheel_base_mm > 0) || !(body_diameter_mm > 0) ||
      forward_speed < 1 || forward_speed > kMaxSpeed || !(motion_timeout_s > 0)) {
    if (error) *error = "Khepera robot options out of range";
    return false;
  }
  return true;
}

std::optional<double> KheperaRobot::ReadingToDistance(int reading, int ambient) {
  if (reading <= ambient) return std::nullopt;
  // Invert the response curve (monotone): bisection on distance.
  double lo = 0, hi = 100;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (KheperaModel::Response(mid) > reading ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

KheperaRobot::KheperaRobot(SerialTransport* t, const KheperaRobotOptions& o)
    : transport_(t), options_(o) {
  description_.length_unit = "mm";
  description_.body_diameter = o.body_diameter_mm;
  for (const Pose2d& m : KheperaModel::SensorPoses()) {
    // Distances cross the interface from the robot's centre: the sensor's offset
    // along its heading plus its own range.
    const double along = m.x * std::cos(m.theta) + m.y * std::sin(m.theta);
    description_.sensors.push_back(
        {m.theta, DegToRad(o.sensor_half_width_deg), along + o.sensor_range_mm});
  }
}

Result<std::unique_ptr<KheperaRobot>> KheperaRobot::Connect(
    SerialTransport* t, const KheperaRobotOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) return Error{why, "khepera"};
  std::unique_ptr<KheperaRobot> r(new KheperaRobot(t, o));
  Result<std::string> v = t->Exchange(FormatVersion());
  if (!v) return v.error();
  if (!ParseVersion(*v)) return Error{"unexpected version reply '" + *v + "'", "khepera"};
  Result<std::string> g = t->Exchange(FormatSetCounters(0, 0));
  if (!g) return g.error();
  return r;
}

bool KheperaRobot::UpdateOdometry() {
  Result<std::string> h = transport_->Exchange(FormatReadPosition());
  if (!h) {
    link_error_ = h.error();
    return false;
  }
  Result<WheelPair> p = ParsePosition(*h);
  if (!p) {
    link_error_ = p.error();
    return false;
  }
  // 32-bit counters: the difference wraps.
  auto delta = [](std::int64_t now, std::int64_t before) {
    return static_cast<std::int64_t>(
        static_cast<std::int32_t>(static_cast<std::uint32_t>(now - before)));
  };
  const double dl = delta(p->left, last_left_) * options_.mm_per_pulse;
  const double dr = delta(p->right, last_right_) * options_.mm_per_pulse;
  last_left_ = p->left;
  last_right_ = p->right;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / options_.wheel_base_mm;
  const double mid = pose_.theta + 0.5 * dth;
  pose_ = {pose_.x + ds * std::cos(mid), pose_.y + ds * std::sin(mid),
           WrapAngle(pose_.theta + dth)};
  encoder_distance_mm_ += 0.5 * (std::abs(dl) + std::abs(dr));
  return true;
}

void KheperaRobot::Sense(std::vector<RangeReading>* readings) {
  readings->assign(8, RangeReading{});
  Result<std::string> n = transport_->Exchange(FormatReadSensors());
  if (!n) {
    link_error_ = n.error();
    return;
  }
  Result<std::array<int, 8>> s = ParseSensors(*n);
  if (!s) {
    link_error_ = s.error();
    return;
  }
  const auto& poses = KheperaModel::SensorPoses();
  for (int k = 0; k < 8; ++k) {
    const std::optional<double> d = ReadingToDistance((*s)[k], options_.ambient_reading);
    if (!d) continue;
    const double along =
        poses[k].x * std::cos(poses[k].theta) + poses[k].y * std::sin(poses[k].theta);
    (*readings)[k].distance = along + *d;
  }
}

MotionOutcome KheperaRobot::Forward(double distance_mm) {
  MotionOutcome out;
  last_bumped_ = false;
  if (!(distance_mm > 0) || link_error_) return out;
  const Pose2d start = pose_;
  const double start_encoders = encoder_distance_mm_;
  Result<std::string> d = FormatSetSpeed(options_.forward_speed, options_.forward_speed);
  if (!d || !transport_->Exchange(*d)) {
    link_error_ = Error{"cannot start the motors", "khepera"};
    return out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (true) {
    if (!UpdateOdometry()) break;
    if (encoder_distance_mm_ - start_encoders >= distance_mm) break;
    // Contact: a front sensor saturated.
    Result<std::string> n = transport_->Exchange(FormatReadSensors());
    if (n) {
      if (Result<std::array<int, 8>> s = ParseSensors(*n);
          s &&
          ((*s)[2] >= options_.contact_reading || (*s)[3] >= options_.contact_reading)) {
        last_bumped_ = true;
        break;
      }
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
        options_.motion_timeout_s) {
      link_error_ = Error{"a forward move did not finish in time", "khepera"};
      break;
    }
  }
  if (Status stopped = Stop(); !stopped && !link_error_) link_error_ = stopped.error();
  UpdateOdometry();
  out.achieved = Distance({start.x, start.y}, {pose_.x, pose_.y});
  out.bumped = last_bumped_;
  return out;
}

MotionOutcome KheperaRobot::Turn(int quarter_turns) {
  MotionOutcome out;
  last_bumped_ = false;
  if (link_error_) return out;
  const double start = pose_.theta;
  // Each wheel travels the quarter circle of half the wheel base.
  const double pulses = quarter_turns * (std::numbers::pi / 2) *
                        (options_.wheel_base_mm / 2) / options_.mm_per_pulse;
  const std::int64_t dl = -std::llround(pulses), dr = std::llround(pulses);
  Result<std::string> c = FormatSetPosition(last_left_ + dl, last_right_ + dr);
  if (!c || !transport_->Exchange(*c)) {
    link_error_ = Error{"cannot start the turn", "khepera"};
    return out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (true) {
    Result<std::string> k = transport_->Exchange(FormatReadStatus());
    if (!k) {
      link_error_ = k.error();
      break;
    }
    if (Result<std::array<int, 6>> st = ParseStatus(*k);
        st && (*st)[0] == 1 && (*st)[3] == 1)
      break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
        options_.motion_timeout_s) {
      link_error_ = Error{"a turn did not finish in time", "khepera"};
      break;
    }
  }
  UpdateOdometry();
  out.achieved = WrapAngle(pose_.theta - start);
  return out;
}

MotionOutcome KheperaRobot::TurnLeft() { return Turn(1); }
MotionOutcome KheperaRobot::TurnRight() { return Turn(-1); }

Status KheperaRobot::Stop() {
  Result<std::string> s = transport_->Exchange(*FormatSetSpeed(0, 0));
  if (!s) return s.error();
  return OkStatus();
}

}  // namespace topocover::khepera
