#include "topocover/floorsim/floor_robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace topocover::floorsim {
namespace {

constexpr double kSenseEveryMm = 5.0;  // FollowWall reads its side sensors this often

}  // namespace

bool FloorRobotOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error) *error = "robot: " + why;
    return false;
  };
  if (!(body_diameter_mm >= 1 && body_diameter_mm <= 2000))
    return fail("the body's diameter must be in [1, 2000] mm");
  if (!(step_mm > 0 && step_mm <= 0.5 * body_diameter_mm))
    return fail("the integration step must be in (0, half the body] mm");
  if (!(distance_noise >= 0 && distance_noise <= 0.5) ||
      !(heading_noise_deg_per_m >= 0 && heading_noise_deg_per_m <= 90) ||
      !(turn_noise_deg >= 0 && turn_noise_deg <= 45))
    return fail("odometry noise must be in [0, 0.5], [0, 90] deg/m and [0, 45] deg");
  if (!(follow_max_angle_deg > 0 && follow_max_angle_deg < 90))
    return fail("the wall-following angle must be in (0, 90) degrees");
  return true;
}

FloorRobot::FloorRobot(const FloorWorld& world, Pose2d start,
                       std::unique_ptr<RangeSensorModel> sensors,
                       const FloorRobotOptions& options)
    : world_(world),
      sensors_(std::move(sensors)),
      options_(options),
      start_(start),
      pose_(start),
      rng_(options.seed) {
  description_.length_unit = "mm";
  description_.body_diameter = options.body_diameter_mm;
  description_.sensors = sensors_->Specs();
  description_.turns_any_angle = true;
  trace_.poses.push_back(pose_);
}

void FloorRobot::Sense(std::vector<RangeReading>* readings) {
  ++senses_;
  sensors_->Read(world_, pose_, rng_, readings);
}

void FloorRobot::Step(double along, double across) {
  const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
  pose_.x += c * along - s * across;
  pose_.y += s * along + c * across;
  path_mm_ += std::hypot(along, across);
  // The odometry: what the wheels say, in the start frame.
  double along_read = along;
  if (options_.distance_noise > 0)
    along_read *=
        1.0 + std::normal_distribution<double>(0, options_.distance_noise)(rng_);
  const double oc = std::cos(odometry_.theta), os = std::sin(odometry_.theta);
  odometry_.x += oc * along_read - os * across;
  odometry_.y += os * along_read + oc * across;
  if (options_.heading_noise_deg_per_m > 0) {
    const double sigma =
        DegToRad(options_.heading_noise_deg_per_m) * std::sqrt(std::abs(along) / 1000.0);
    pose_.theta =
        WrapAngle(pose_.theta + std::normal_distribution<double>(0, sigma)(rng_));
  }
}

MotionOutcome FloorRobot::Forward(double distance) {
  last_bumped_ = false;
  const double r = 0.5 * options_.body_diameter_mm;
  double done = 0;
  while (done < distance) {
    const double step = std::min(options_.step_mm, distance - done);
    const Point2d next{pose_.x + step * std::cos(pose_.theta),
                       pose_.y + step * std::sin(pose_.theta)};
    if (!Collides(world_, next, r)) {
      Step(step, 0);
      done += step;
      continue;
    }
    // Contact within this step: go as far as the body fits (to 1/64 of the step).
    double lo = 0, hi = step;
    for (int k = 0; k < 6; ++k) {
      const double mid = 0.5 * (lo + hi);
      const Point2d at{pose_.x + mid * std::cos(pose_.theta),
                       pose_.y + mid * std::sin(pose_.theta)};
      (Collides(world_, at, r) ? hi : lo) = mid;
    }
    if (lo > 0) Step(lo, 0);
    done += lo;
    last_bumped_ = true;
    ++contacts_;
    break;
  }
  trace_.poses.push_back(pose_);
  return {done, last_bumped_};
}

template <typename InField>
std::optional<double> FloorRobot::Nearest(InField in_field) {
  Sense(&scratch_);
  std::optional<double> nearest;
  const std::vector<RangeSensorSpec>& specs = description_.sensors;
  for (std::size_t k = 0; k < specs.size() && k < scratch_.size(); ++k) {
    if (!scratch_[k].distance || !in_field(specs[k])) continue;
    if (const std::optional<double> d = in_field.Room(specs[k], *scratch_[k].distance))
      nearest = nearest ? std::min(*nearest, *d) : *d;
  }
  return nearest;
}

MotionOutcome FloorRobot::CloseIn(double distance, double gap) {
  // How far the body can go before it touches a point a front-half sensor reads
  // (its field's centre line), as the robot measures it.
  struct Ahead {
    double body_r;
    bool operator()(const RangeSensorSpec& s) const {
      return std::abs(s.bearing_rad) < 0.4 * std::numbers::pi;
    }
    std::optional<double> Room(const RangeSensorSpec& s, double reading) const {
      const double lateral = reading * std::sin(s.bearing_rad);
      if (std::abs(lateral) >= body_r) return std::nullopt;
      return reading * std::cos(s.bearing_rad) -
             std::sqrt(body_r * body_r - lateral * lateral);
    }
  };
  const std::optional<double> room = Nearest(Ahead{0.5 * options_.body_diameter_mm});
  const double go = room ? std::min(distance, *room - gap) : distance;
  if (go <= 0) {
    last_bumped_ = false;
    return {0, false};
  }
  const MotionOutcome m = Forward(go);
  close_in_contacts_ += m.bumped ? 1 : 0;
  return m;
}

MotionOutcome FloorRobot::FollowWall(double distance, int side, double gap,
                                     double max_shift) {
  last_bumped_ = false;
  const double r = 0.5 * options_.body_diameter_mm;
  // The side sensors: facing `side`, within 0.2 rad of square to the heading.
  struct Beside {
    int side;
    double body_r;
    bool operator()(const RangeSensorSpec& s) const {
      return std::abs(s.bearing_rad - side * std::numbers::pi / 2) <= 0.2;
    }
    std::optional<double> Room(const RangeSensorSpec&, double reading) const {
      return reading - body_r;
    }
  };
  const double slope = std::tan(DegToRad(options_.follow_max_angle_deg));
  const double lo_shift = std::min(0.0, max_shift), hi_shift = std::max(0.0, max_shift);
  double shift = 0, done = 0, target = max_shift, since_sense = kSenseEveryMm;
  while (done < distance) {
    if (since_sense >= kSenseEveryMm) {
      since_sense = 0;
      const std::optional<double> wall = Nearest(Beside{side, r});
      target = wall ? std::clamp(shift + (*wall - gap), lo_shift, hi_shift) : max_shift;
    }
    const double step = std::min(options_.step_mm, distance - done);
    const double across = std::clamp(target - shift, -slope * step, slope * step);
    auto fits = [&](double a, double c) {
      const double cs = std::cos(pose_.theta), sn = std::sin(pose_.theta);
      return !Collides(
          world_, {pose_.x + cs * a - sn * side * c, pose_.y + sn * a + cs * side * c},
          r);
    };
    if (fits(step, across)) {
      Step(step, side * across);
      shift += across;
    } else if (fits(step, 0)) {
      Step(step, 0);
    } else {
      last_bumped_ = true;
      ++contacts_;
      ++follow_contacts_;
      break;
    }
    done += step;
    since_sense += step;
    if (std::fmod(done, kSenseEveryMm) < options_.step_mm) trace_.poses.push_back(pose_);
  }
  trace_.poses.push_back(pose_);
  return {done, last_bumped_};
}

MotionOutcome FloorRobot::Rotate(double angle) {
  last_bumped_ = false;
  odometry_.theta = WrapAngle(odometry_.theta + angle);
  double turn = angle;
  if (options_.turn_noise_deg > 0) {
    const double sigma =
        options_.turn_noise_deg * std::abs(angle) / (std::numbers::pi / 2);
    if (sigma > 0) turn += DegToRad(std::normal_distribution<double>(0, sigma)(rng_));
  }
  pose_.theta = WrapAngle(pose_.theta + turn);
  trace_.poses.push_back(pose_);
  return {angle, false};
}

}  // namespace topocover::floorsim
