#include "topocover/khepera/khepera_robot.h"

#include "topocover/khepera/khepera_model.h"
#include "topocover/khepera/protocol.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace topocover::khepera {

bool KheperaRobotOptions::IsValid(std::string* error) const {
  if (!(mm_per_pulse > 0) || !(wheel_base_mm > 0) || !(body_diameter_mm > 0) ||
      forward_speed < 1 || forward_speed > kMaxSpeed || approach_speed < 1 ||
      approach_speed > forward_speed || !(approach_mm >= 0) || malformed_retries < 0 ||
      max_encoder_jump < 1 || !(motion_timeout_s > 0)) {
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
  if (!r->Ask<Version>(FormatVersion(), ParseVersion)) {
    return r->link_error_ ? *r->link_error_ : Error{"no version reply", "khepera"};
  }
  if (!r->Ask<bool>(FormatSetCounters(0, 0), [](std::string_view l) -> Result<bool> {
        if (Status s = ParseAck(l, 'g'); !s) return s.error();
        return true;
      })) {
    return r->link_error_ ? *r->link_error_
                          : Error{"cannot reset the encoders", "khepera"};
  }
  return r;
}

bool KheperaRobot::Cancelled() {
  if (cancel_ && cancel_->load()) {
    if (!link_error_) link_error_ = Error{"stopped", "khepera"};
    return true;
  }
  return link_error_.has_value();
}

template <class T, class Parse>
std::optional<T> KheperaRobot::Ask(const std::string& command, Parse parse) {
  for (int attempt = 0; attempt <= options_.malformed_retries; ++attempt) {
    Result<std::string> line = transport_->Exchange(command);
    if (!line) {
      link_error_ = line.error();
      return std::nullopt;
    }
    auto value = parse(*line);
    if (value) return T(std::move(value).value());
    ++malformed_;
    if (attempt == options_.malformed_retries) link_error_ = value.error();
  }
  return std::nullopt;
}

namespace {
Result<bool> Ack(std::string_view line, char letter) {
  if (Status s = ParseAck(line, letter); !s) return s.error();
  return true;
}
}  // namespace

bool KheperaRobot::UpdateOdometry(Motion motion) {
  // 32-bit counters: the difference wraps.
  auto delta = [](std::int64_t now, std::int64_t before) {
    return static_cast<std::int64_t>(
        static_cast<std::int32_t>(static_cast<std::uint32_t>(now - before)));
  };
  std::optional<WheelPair> p;
  for (int read = 0; read < 3; ++read) {
    p = Ask<WheelPair>(FormatReadPosition(), ParsePosition);
    if (!p) return false;
    const std::int64_t l = delta(p->left, last_left_), r = delta(p->right, last_right_);
    const std::int64_t mismatch = motion == Motion::kStraight ? std::abs(l - r)
                                  : motion == Motion::kTurn   ? std::abs(l + r)
                                                              : 0;
    if (std::abs(l) <= options_.max_encoder_jump &&
        std::abs(r) <= options_.max_encoder_jump && mismatch <= options_.wheel_mismatch) {
      break;
    }
    ++suspicious_counts_;
  }
  const double dl = delta(p->left, last_left_) * options_.mm_per_pulse;
  const double dr = delta(p->right, last_right_) * options_.mm_per_pulse;
  last_left_ = p->left;
  last_right_ = p->right;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / options_.wheel_base_mm;
  const double mid = pose_.theta + 0.5 * dth;
  pose_ = {pose_.x + ds * std::cos(mid), pose_.y + ds * std::sin(mid),
           WrapAngle(pose_.theta + dth)};
  // The centre's travel: a turn in place adds nothing.
  encoder_distance_mm_ += std::abs(ds);
  return true;
}

void KheperaRobot::Sense(std::vector<RangeReading>* readings) {
  readings->assign(8, RangeReading{});
  if (Cancelled()) return;
  const std::optional<std::array<int, 8>> s =
      Ask<std::array<int, 8>>(FormatReadSensors(), ParseSensors);
  if (!s) return;
  const auto& poses = KheperaModel::SensorPoses();
  for (int k = 0; k < 8; ++k) {
    const std::optional<double> d = ReadingToDistance((*s)[k], options_.ambient_reading);
    if (!d) continue;
    const double along =
        poses[k].x * std::cos(poses[k].theta) + poses[k].y * std::sin(poses[k].theta);
    (*readings)[k].distance = along + *d;
  }
  if (sample_observer_) sample_observer_({*s, *readings, pose_});
}

MotionOutcome KheperaRobot::Forward(double distance_mm) {
  MotionOutcome out;
  last_bumped_ = false;
  if (!(distance_mm > 0) || Cancelled()) return out;
  const Pose2d start = pose_;
  const double start_encoders = encoder_distance_mm_;
  int speed = 0;
  auto set_speed = [&](int v) {
    if (v == speed) return true;
    Result<std::string> d = FormatSetSpeed(v, v);
    if (!d || !Ask<bool>(*d, [](std::string_view l) { return Ack(l, 'd'); }))
      return false;
    speed = v;
    return true;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (!Cancelled()) {
    const double remaining = distance_mm - (encoder_distance_mm_ - start_encoders);
    if (remaining <= 0) break;
    if (!set_speed(remaining > options_.approach_mm ? options_.forward_speed
                                                    : options_.approach_speed)) {
      break;
    }
    // Contact: a sensor of the front half saturated.
    const std::optional<std::array<int, 8>> s =
        Ask<std::array<int, 8>>(FormatReadSensors(), ParseSensors);
    if (!s) break;
    // Sensors 1 to 4 face the front half: 45, 0, 0 and -45 degrees.
    if (std::max({(*s)[1], (*s)[2], (*s)[3], (*s)[4]}) >= options_.contact_reading) {
      last_bumped_ = true;
      ++contacts_;
      break;
    }
    if (!UpdateOdometry(Motion::kStraight)) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
        options_.motion_timeout_s) {
      link_error_ = Error{"a forward move did not finish in time", "khepera"};
      break;
    }
  }
  // Stop whatever happened (a failed link gets one more try).
  if (Status stopped = Stop(); !stopped && !link_error_) link_error_ = stopped.error();
  if (!link_error_) UpdateOdometry(Motion::kStraight);
  out.achieved = Distance({start.x, start.y}, {pose_.x, pose_.y});
  out.bumped = last_bumped_;
  return out;
}

MotionOutcome KheperaRobot::Turn(int quarter_turns) {
  MotionOutcome out;
  last_bumped_ = false;
  if (Cancelled()) return out;
  const double start = pose_.theta;
  double target = start + quarter_turns * (std::numbers::pi / 2);
  if (options_.snap_turns) {
    // The nearest multiple of 90 degrees of the start heading past this turn.
    target = std::round(target / (std::numbers::pi / 2)) * (std::numbers::pi / 2);
  }
  const double tolerance = DegToRad(options_.turn_tolerance_deg);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const double angle = std::remainder(target - pose_.theta, 2 * std::numbers::pi);
    if (attempt > 0 && std::abs(angle) <= tolerance) break;
    // Each wheel travels the arc of half the wheel base.
    const double pulses = angle * (options_.wheel_base_mm / 2) / options_.mm_per_pulse;
    const std::int64_t dl = -std::llround(pulses), dr = std::llround(pulses);
    Result<std::string> c = FormatSetPosition(last_left_ + dl, last_right_ + dr);
    if (!c || !Ask<bool>(*c, [](std::string_view l) { return Ack(l, 'c'); })) {
      if (!link_error_) link_error_ = Error{"cannot start the turn", "khepera"};
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    while (!Cancelled()) {
      // The encoders too, so that no read sees more than one poll's motion.
      if (!UpdateOdometry(Motion::kTurn)) break;
      const std::optional<std::array<int, 6>> st =
          Ask<std::array<int, 6>>(FormatReadStatus(), ParseStatus);
      if (!st) break;
      if ((*st)[0] == 1 && (*st)[3] == 1) break;
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
          options_.motion_timeout_s) {
        link_error_ = Error{"a turn did not finish in time", "khepera"};
        break;
      }
    }
    if (link_error_) break;
    // A garbled status can end the wait early: the encoders say where it is.
    if (!UpdateOdometry(Motion::kTurn)) break;
  }
  if (link_error_) {
    // The link error is what the caller sees; the stop is a best effort.
    static_cast<void>(Stop());
    return out;
  }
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
