#include "topocover/khepera/khepera_robot.h"

#include "topocover/floorsim/infrared_model.h"
#include "topocover/khepera/khepera_model.h"
#include "topocover/khepera/protocol.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

namespace topocover::khepera {

bool KheperaRobotOptions::IsValid(std::string* error) const {
  // Each option with the range it must lie in, said by name when it does not.
  const struct {
    const char* name;
    bool ok;
    const char* range;
  } checks[] = {
      {"mm_per_pulse", mm_per_pulse > 0, "> 0"},
      {"wheel_base_mm", wheel_base_mm > 0, "> 0"},
      {"body_diameter_mm", body_diameter_mm > 0, "> 0"},
      {"forward_speed", forward_speed >= 1 && forward_speed <= kMaxSpeed, "1 to 127"},
      {"approach_speed", approach_speed >= 1 && approach_speed <= forward_speed,
       "1 to forward_speed"},
      {"approach_mm", approach_mm >= 0, ">= 0"},
      {"malformed_retries", malformed_retries >= 0, ">= 0"},
      {"saturated_reading", saturated_reading >= 1 && saturated_reading <= 1023,
       "1 to 1023"},
      {"saturated_reads_to_stop", saturated_reads_to_stop >= 1, ">= 1"},
      {"max_encoder_jump", max_encoder_jump >= 1, ">= 1"},
      {"motion_timeout_s", motion_timeout_s > 0, "> 0"},
      {"follow_lateral_gain", follow_lateral_gain >= 0, ">= 0"},
      {"follow_max_angle_deg", follow_max_angle_deg >= 0 && follow_max_angle_deg <= 60,
       "0 to 60"},
      {"follow_heading_gain", follow_heading_gain >= 0, ">= 0"},
      {"follow_max_delta", follow_max_delta >= 0 && follow_max_delta < forward_speed,
       "0 to forward_speed - 1"},
      {"follow_settle_mm", follow_settle_mm >= 0, ">= 0"},
      {"close_in_measure_mm", close_in_measure_mm > 0, "> 0"},
      {"close_in_reads", close_in_reads >= 1, ">= 1"},
      {"close_in_agree_mm", close_in_agree_mm >= 0, ">= 0"},
  };
  for (const auto& c : checks) {
    if (c.ok) continue;  // NaN fails every comparison above, so it lands here
    if (error)
      *error = std::string("Khepera robot option ") + c.name + " must be " + c.range;
    return false;
  }
  return true;
}

std::optional<double> KheperaRobot::ReadingToDistance(int reading, int ambient) {
  return floorsim::InfraredModel::ReadingToDistance(reading, ambient);
}

KheperaRobot::KheperaRobot(SerialTransport* t, const KheperaRobotOptions& o)
    : transport_(t), options_(o) {
  description_.length_unit = "mm";
  description_.body_diameter = o.body_diameter_mm;
  description_.sensors =
      floorsim::InfraredModel::KheperaSpecs(o.sensor_half_width_deg, o.sensor_range_mm);
  description_.turns_any_angle = true;
}

Result<std::unique_ptr<KheperaRobot>> KheperaRobot::Connect(
    SerialTransport* t, const KheperaRobotOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) return Error{why, "khepera"};
  std::unique_ptr<KheperaRobot> r(new KheperaRobot(t, o));
  // The port is open: whatever goes wrong from here, the motors are told to stop
  // (the robot may have been left moving by an earlier run).
  auto fail = [&r](Error e) -> Error {
    static_cast<void>(r->Stop());
    return e;
  };
  if (!r->Ask<Version>(FormatVersion(), ParseVersion)) {
    return fail(r->link_error_ ? *r->link_error_ : Error{"no version reply", "khepera"});
  }
  if (!r->Ask<bool>(FormatSetCounters(0, 0), [](std::string_view l) -> Result<bool> {
        if (Status s = ParseAck(l, 'g'); !s) return s.error();
        return true;
      })) {
    return fail(r->link_error_ ? *r->link_error_
                               : Error{"cannot reset the encoders", "khepera"});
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

// How far the count pair p lies from every non-negative mix of the speed pairs a
// and b, scaled so that against equal speeds it is |left - right| (pulses).
double MixMismatch(Point2d p, Point2d a, Point2d b) {
  double na = std::hypot(a.x, a.y), nb = std::hypot(b.x, b.y);
  if (na == 0 && nb == 0) return 0.0;
  if (na == 0) std::tie(a, na) = std::pair{b, nb};
  if (nb == 0) std::tie(b, nb) = std::pair{a, na};
  const Point2d ua{a.x / na, a.y / na}, ub{b.x / nb, b.y / nb};
  auto to_ray = [&](Point2d u) {
    const double t = p.x * u.x + p.y * u.y;
    return t <= 0 ? std::hypot(p.x, p.y) : std::hypot(p.x - t * u.x, p.y - t * u.y);
  };
  const double cross = ua.x * ub.y - ua.y * ub.x;
  double d = std::min(to_ray(ua), to_ray(ub));
  if (std::abs(cross) > 1e-9) {
    // Inside the cone between the two rays: p = alpha ua + beta ub, both >= 0.
    const double alpha = (p.x * ub.y - p.y * ub.x) / cross,
                 beta = (ua.x * p.y - ua.y * p.x) / cross;
    if (alpha >= 0 && beta >= 0) d = 0;
  } else if (ua.x * ub.x + ua.y * ub.y < 0) {
    d = std::abs(p.x * ua.y - p.y * ua.x);  // opposite rays: the whole line
  }
  return std::sqrt(2.0) * d;
}
// The nearest multiple of 90 degrees: the start frame's quarter headings.
double NearestQuarter(double theta) {
  const double quarter = std::numbers::pi / 2;
  return std::round(theta / quarter) * quarter;
}
}  // namespace

bool KheperaRobot::UpdateOdometry(const SpeedSpan& speeds) {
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
    const double mismatch = MixMismatch({static_cast<double>(l), static_cast<double>(r)},
                                        {speeds.left_before, speeds.right_before},
                                        {speeds.left_now, speeds.right_now});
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

std::optional<double> KheperaRobot::CentreDistance(int sensor, int reading) const {
  return floorsim::InfraredModel::CentreDistance(sensor, reading,
                                                 options_.ambient_reading);
}

void KheperaRobot::Sense(std::vector<RangeReading>* readings) {
  readings->assign(8, RangeReading{});
  if (Cancelled()) return;
  const std::optional<std::array<int, 8>> s = ReadSensors();
  if (!s) return;
  for (int k = 0; k < 8; ++k) (*readings)[k].distance = CentreDistance(k, (*s)[k]);
  if (sample_observer_) sample_observer_({*s, *readings, pose_});
}

std::optional<std::array<int, 8>> KheperaRobot::ReadSensors() {
  std::optional<std::array<int, 8>> raw =
      Ask<std::array<int, 8>>(FormatReadSensors(), ParseSensors);
  if (!raw) return raw;
  const bool saturated = std::all_of(
      raw->begin(), raw->end(), [&](int v) { return v >= options_.saturated_reading; });
  saturated_reads_ += saturated ? 1 : 0;
  saturated_run_ = saturated ? saturated_run_ + 1 : 0;
  if (saturated_run_ >= options_.saturated_reads_to_stop && !link_error_) {
    link_error_ = Error{fmt::format("all eight proximity sensors read {} or more in {} "
                                    "reads in a row: a sensor or cable fault (no arena "
                                    "touches a robot on every side)",
                                    options_.saturated_reading, saturated_run_),
                        "khepera"};
  }
  return raw;
}

void KheperaRobot::ObserveAfterMove(const std::array<int, 8>& raw) {
  if (!sample_observer_) return;
  SensorSample sample{raw, std::vector<RangeReading>(8), pose_};
  for (int k = 0; k < 8; ++k) sample.distances[k].distance = CentreDistance(k, raw[k]);
  sample_observer_(sample);
}

MotionOutcome KheperaRobot::Forward(double distance_mm) {
  return Drive(distance_mm, nullptr);
}

MotionOutcome KheperaRobot::FollowWall(double distance_mm, int side, double gap_mm,
                                       double max_shift_mm) {
  if (side != 1 && side != -1) return Drive(distance_mm, nullptr);
  const Following f{side, std::max(0.0, gap_mm), max_shift_mm};
  return Drive(distance_mm, &f);
}

MotionOutcome KheperaRobot::CloseIn(double distance_mm, double gap_mm) {
  MotionOutcome out;
  if (!(distance_mm > 0) || Cancelled()) return out;
  // The surface is about distance + gap ahead (the caller's estimate): first to
  // where the sensors measure well.
  const double first = distance_mm + gap_mm - options_.close_in_measure_mm;
  if (first > 0.5) {
    out = Drive(first, nullptr);
    if (out.bumped || link_error_ || Cancelled()) return out;
  }
  // The gap ahead by the two forward sensors (2 and 3), their readings averaged.
  std::array<double, 2> sum{0, 0};
  for (int k = 0; k < options_.close_in_reads; ++k) {
    const auto n = ReadSensors();
    if (!n) return out;
    sum[0] += (*n)[2];
    sum[1] += (*n)[3];
  }
  std::array<double, 2> gaps{};
  for (int k = 0; k < 2; ++k) {
    const int mean = static_cast<int>(std::lround(sum[k] / options_.close_in_reads));
    if (mean >= options_.contact_reading) return out;  // nearer than it can tell
    const std::optional<double> d = CentreDistance(2 + k, mean);
    if (!d) return out;  // a corner or a post: only one sensor sees it
    gaps[k] = *d - 0.5 * options_.body_diameter_mm;
  }
  if (std::abs(gaps[0] - gaps[1]) > options_.close_in_agree_mm) return out;
  const double creep =
      std::min(std::min(gaps[0], gaps[1]) - gap_mm, distance_mm - out.achieved);
  if (creep > 0.3) {
    const MotionOutcome last = Drive(creep, nullptr, /*creep=*/true);
    out.achieved += last.achieved;
  }
  return out;
}

MotionOutcome KheperaRobot::Drive(double distance_mm, const Following* follow,
                                  bool creep) {
  MotionOutcome out;
  last_bumped_ = false;
  if (!(distance_mm > 0) || Cancelled()) return out;
  const Pose2d start = pose_;
  const double start_encoders = encoder_distance_mm_;
  // Following a wall: progress and the sideways offset are measured on the move's
  // start heading (a quarter of the start frame's when turns are snapped).
  const double heading = options_.snap_turns ? NearestQuarter(start.theta) : start.theta;
  const Point2d along{std::cos(heading), std::sin(heading)};
  const Point2d toward =
      follow ? Point2d{-follow->side * along.y, follow->side * along.x} : Point2d{};
  auto progress = [&] {
    if (!follow) return encoder_distance_mm_ - start_encoders;
    return (pose_.x - start.x) * along.x + (pose_.y - start.y) * along.y;
  };
  int left = 0, right = 0;
  SpeedSpan span;  // the speeds since the last encoder read and those set since
  auto set_speeds = [&](int l, int r) {
    if (l == left && r == right) return true;
    Result<std::string> d = FormatSetSpeed(l, r);
    if (!d || !Ask<bool>(*d, [](std::string_view line) { return Ack(line, 'd'); }))
      return false;
    left = l;
    right = r;
    span.left_now = l;
    span.right_now = r;
    return true;
  };
  std::optional<std::array<int, 8>> sensors;
  // Wanted sideways offset towards the wall, mm: none towards an obstacle not seen
  // yet (but away from it if asked), then as the side sensor allows.
  double target = follow ? std::min(follow->max_shift_mm, 0.0) : 0.0;
  double residual = 0.0;  // of the speed difference, carried between polls
  const auto t0 = std::chrono::steady_clock::now();
  while (!Cancelled()) {
    const double remaining = distance_mm - progress();
    if (remaining <= 0) break;
    const int base = remaining > options_.approach_mm && !creep ? options_.forward_speed
                                                                : options_.approach_speed;
    int turn = 0;  // pulses per 10 ms added to the right wheel, taken from the left
    if (follow && base == options_.forward_speed) {
      const double lateral =
          (pose_.x - start.x) * toward.x + (pose_.y - start.y) * toward.y;
      const double off = WrapAngle(pose_.theta - heading);  // + = anticlockwise
      const int k = follow->side > 0 ? 0 : 5;               // the side sensor
      if (sensors) {
        if (const std::optional<double> d = CentreDistance(k, (*sensors)[k])) {
          // The wall's offset from the start line (the side sensor looks square
          // to the start heading, but for the heading error).
          const double wall = lateral + *d * std::cos(off);
          target = std::min(wall - 0.5 * options_.body_diameter_mm - follow->gap_mm,
                            follow->max_shift_mm);
        }
      }
      const double max_angle = DegToRad(options_.follow_max_angle_deg);
      const double want =
          remaining > options_.follow_settle_mm
              ? std::clamp(options_.follow_lateral_gain * (target - lateral), -max_angle,
                           max_angle)
              : 0.0;
      // Towards the wall is anticlockwise on the left, clockwise on the right.
      residual += options_.follow_heading_gain * (follow->side * want - off);
      turn = std::clamp(static_cast<int>(std::lround(residual)),
                        -options_.follow_max_delta, options_.follow_max_delta);
      residual = std::clamp(residual - turn, -1.0, 1.0);
    }
    if (!set_speeds(base - turn, base + turn)) break;
    sensors = ReadSensors();
    if (!sensors) break;
    // Contact: a sensor of the front half saturated. Sensors 1 to 4 face the front
    // half: 45, 0, 0 and -45 degrees.
    if (!creep && std::max({(*sensors)[1], (*sensors)[2], (*sensors)[3],
                            (*sensors)[4]}) >= options_.contact_reading) {
      last_bumped_ = true;
      ++contacts_;
      break;
    }
    if (!UpdateOdometry(span)) break;
    span.left_before = span.left_now;
    span.right_before = span.right_now;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
        options_.motion_timeout_s) {
      link_error_ = Error{"a forward move did not finish in time", "khepera"};
      break;
    }
  }
  // Stop whatever happened (a failed link gets one more try).
  if (Status stopped = Stop(); !stopped && !link_error_) link_error_ = stopped.error();
  span.left_now = span.right_now = 0;
  if (!link_error_) UpdateOdometry(span);
  if (follow && !link_error_ &&
      std::abs(WrapAngle(pose_.theta - heading)) >
          DegToRad(options_.turn_tolerance_deg)) {
    RotateTo(heading);  // face the start heading again
  }
  // Where the move ended, with the last readings of its polls: the log's odometry
  // path has a vertex at every move's end, not only where the controller sensed.
  if (sensors && !link_error_) ObserveAfterMove(*sensors);
  out.achieved = follow ? progress() : Distance({start.x, start.y}, {pose_.x, pose_.y});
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
    target = NearestQuarter(target);  // of the start frame, past this turn
  }
  if (!RotateTo(target)) {
    // The link error is what the caller sees; the stop is a best effort.
    static_cast<void>(Stop());
    return out;
  }
  out.achieved = WrapAngle(pose_.theta - start);
  return out;
}

bool KheperaRobot::RotateTo(double target) {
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
    // The wheels turn opposite ways.
    const double sign = angle >= 0 ? 1.0 : -1.0;
    const SpeedSpan turning{-sign, sign, -sign, sign};
    const auto t0 = std::chrono::steady_clock::now();
    while (!Cancelled()) {
      // The encoders too, so that no read sees more than one poll's motion.
      if (!UpdateOdometry(turning)) break;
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
    if (!UpdateOdometry(turning)) break;
  }
  return !link_error_;
}

MotionOutcome KheperaRobot::TurnLeft() { return Turn(1); }
MotionOutcome KheperaRobot::TurnRight() { return Turn(-1); }

MotionOutcome KheperaRobot::TurnBy(double radians) {
  MotionOutcome out;
  last_bumped_ = false;
  if (Cancelled()) return out;
  const double start = pose_.theta;
  if (!RotateTo(start + std::remainder(radians, 2 * std::numbers::pi))) {
    static_cast<void>(Stop());  // the link error is what the caller sees
    return out;
  }
  out.achieved = WrapAngle(pose_.theta - start);
  return out;
}

Status KheperaRobot::Stop() {
  Result<std::string> s = transport_->Exchange(*FormatSetSpeed(0, 0));
  if (!s) return s.error();
  return OkStatus();
}

}  // namespace topocover::khepera
