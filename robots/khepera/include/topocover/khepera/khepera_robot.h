// The robot interface on a Khepera over its serial link, in millimetres: infra-red
// readings to obstacle distances through the response curve, encoders to odometry,
// forward moves by the speed command with encoder feedback (optionally following a
// wall with a controller on the side sensors), 90 degree turns by the position
// command while polling the motion controller's status.
#pragma once

#include "topocover/controller/robot.h"
#include "topocover/core/error.h"
#include "topocover/khepera/serial_transport.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace topocover::khepera {

struct KheperaRobotOptions {
  double mm_per_pulse = 0.08;
  double wheel_base_mm = 52.7;
  double body_diameter_mm = 55.0;
  // Forward speed, pulses per 10 ms (8 mm/s per pulse per 10 ms).
  int forward_speed = 5;
  // A front reading at least this high means contact: the move stops as a bump.
  int contact_reading = 1000;
  // Readings at or below this are "nothing seen" (the ambient level).
  int ambient_reading = 120;
  // Each sensor's field: half width in degrees, and the farthest distance it
  // reports from its own position (the response curve's range), mm.
  double sensor_half_width_deg = 20.0;
  double sensor_range_mm = 50.0;
  // The last millimetres of a forward move run at this slower speed, so the move
  // ends within a fraction of a millimetre of its target.
  int approach_speed = 1;
  double approach_mm = 4.0;
  // Re-ask a command this many times when its reply is malformed (a garbled line
  // that still starts with the right letter). Re-read the encoders (up to twice)
  // when a wheel seems to have jumped more than `max_encoder_jump` pulses since the
  // last read, or when the two wheels disagree with the motion by more than
  // `wheel_mismatch` pulses (equal steps going straight, opposite ones turning): a
  // garbled digit changes one wheel's count only.
  int malformed_retries = 3;
  // Proximity readings at or above `saturated_reading` on all eight sensors in
  // `saturated_reads_to_stop` reads in a row stop the run with an error: no arena
  // surrounds a robot on every side at contact, a sensor or cable fault does.
  int saturated_reading = 1020;
  int saturated_reads_to_stop = 5;
  int max_encoder_jump = 250;
  int wheel_mismatch = 24;
  // A turn that ends farther than this from its target heading (by the encoders)
  // is corrected, up to twice.
  double turn_tolerance_deg = 1.0;
  // Turns end on the nearest multiple of 90 degrees of the start heading as the
  // odometry sees it, so turning errors do not add up.
  bool snap_turns = true;
  // Wall following (FollowWall): the lateral error sets the wanted heading off the
  // move's start heading, `follow_lateral_gain` rad per mm, at most
  // `follow_max_angle_deg`; the heading error sets the wheels' speed difference,
  // `follow_heading_gain` pulses per 10 ms per rad on each wheel, at most
  // `follow_max_delta`; the last `follow_settle_mm` of a move steer back to the
  // start heading (a turn in place corrects what is left beyond turn_tolerance_deg).
  double follow_lateral_gain = 0.02;
  double follow_max_angle_deg = 25.0;
  double follow_heading_gain = 6.0;
  int follow_max_delta = 3;
  double follow_settle_mm = 15.0;
  // CloseIn: the body first comes to `close_in_measure_mm` of the surface ahead
  // (where the forward sensors still resolve distance well: about 14 mm from
  // them), reads them `close_in_reads` times at rest, and covers what is left to
  // the gap asked for by odometry at the approach speed, the contact stop off (both
  // forward sensors must see the surface, within `close_in_agree_mm` of each other:
  // a face, not a corner).
  double close_in_measure_mm = 11.0;
  int close_in_reads = 3;
  double close_in_agree_mm = 4.0;
  // Give up a motion after this long without reaching its target, seconds.
  double motion_timeout_s = 30.0;
  bool IsValid(std::string* error) const;
};

class KheperaRobot final : public Robot {
 public:
  // `transport` must outlive the robot. Resets the encoders (G,0,0).
  static Result<std::unique_ptr<KheperaRobot>> Connect(
      SerialTransport* transport, const KheperaRobotOptions& options = {});

  const RobotDescription& Description() const override { return description_; }
  void Sense(std::vector<RangeReading>* readings) override;
  Pose2d Odometry() const override { return pose_; }
  MotionOutcome Forward(double distance_mm) override;
  MotionOutcome CloseIn(double distance_mm, double gap_mm) override;
  MotionOutcome FollowWall(double distance_mm, int side, double gap_mm,
                           double max_shift_mm) override;
  MotionOutcome TurnLeft() override;
  MotionOutcome TurnRight() override;
  // By any angle, to the turn tolerance, unsnapped. With snap_turns the next quarter
  // turn, and a wall following's heading, come back to the start frame's quarters.
  MotionOutcome TurnBy(double radians) override;
  bool LastMoveBumped() const override { return last_bumped_; }

  // Stops the motors (D,0,0); safe to call at any time.
  Status Stop();
  // The last link failure, if any (the interface's calls cannot return one).
  const std::optional<Error>& link_error() const { return link_error_; }
  // Encoder path length so far: the distance the centre travelled (the mean of the
  // two wheels' signed travel, summed in absolute value), mm.
  double encoder_distance_mm() const { return encoder_distance_mm_; }
  // Distance from a sensor's reading, mm from the sensor; nullopt at ambient.
  static std::optional<double> ReadingToDistance(int reading, int ambient);

  // A flag (set by a signal handler, say) that stops any motion in progress with
  // D,0,0 and fails every later call with link_error() "stopped".
  void SetCancelFlag(const std::atomic<bool>* cancel) { cancel_ = cancel; }
  // Called with every sensor sample Sense takes, and at the end of every forward
  // move with the last readings its polls took: the raw readings and the distances
  // from the robot's centre (nullopt at ambient), with the odometry at that moment.
  struct SensorSample {
    std::array<int, 8> raw{};
    std::vector<RangeReading> distances;
    Pose2d odometry;
  };
  void SetSampleObserver(std::function<void(const SensorSample&)> observer) {
    sample_observer_ = std::move(observer);
  }
  long long malformed_replies() const { return malformed_; }
  // Sensor reads in which all eight sensors were saturated.
  long long saturated_reads() const { return saturated_reads_; }
  // Encoder reads that looked garbled and were read again.
  long long suspicious_counts() const { return suspicious_counts_; }
  long long contacts() const { return contacts_; }

 private:
  KheperaRobot(SerialTransport* t, const KheperaRobotOptions& o);
  // The wheel speeds (pulses per 10 ms) in force since the last encoder read and
  // those set since: a read's counts must be a non-negative mix of the two (a
  // garbled digit changes one wheel's count only). Both zero: no check.
  struct SpeedSpan {
    double left_before = 0, right_before = 0, left_now = 0, right_now = 0;
  };
  bool UpdateOdometry(const SpeedSpan& speeds);
  // Hands the last reading of a forward move, with the odometry where it ended, to
  // the sample observer.
  void ObserveAfterMove(const std::array<int, 8>& raw);
  struct Following {
    int side = 1;
    double gap_mm = 0, max_shift_mm = 0;
  };
  // `creep`: the whole move at the approach speed with the contact stop off (the
  // last millimetres to a surface measured just before).
  MotionOutcome Drive(double distance_mm, const Following* follow, bool creep = false);
  // What sensor `sensor` (0 to 7) sees at `reading`, as a distance from the robot's
  // centre along the sensor's heading; nullopt at the ambient level.
  std::optional<double> CentreDistance(int sensor, int reading) const;
  MotionOutcome Turn(int quarter_turns);
  // Turns in place to `target` (odometry heading), correcting up to twice.
  bool RotateTo(double target);
  // Sends `command` and parses its reply, re-asking on a malformed one.
  template <class T, class Parse>
  std::optional<T> Ask(const std::string& command, Parse parse);
  // The eight proximity readings (nullopt when the link failed), watched for sensors
  // stuck at saturation.
  std::optional<std::array<int, 8>> ReadSensors();
  bool Cancelled();

  SerialTransport* transport_;
  KheperaRobotOptions options_;
  RobotDescription description_;
  Pose2d pose_;
  std::int64_t last_left_ = 0, last_right_ = 0;
  double encoder_distance_mm_ = 0;
  bool last_bumped_ = false;
  std::optional<Error> link_error_;
  const std::atomic<bool>* cancel_ = nullptr;
  std::function<void(const SensorSample&)> sample_observer_;
  long long malformed_ = 0;
  long long saturated_reads_ = 0;
  int saturated_run_ = 0;  // consecutive saturated reads
  long long suspicious_counts_ = 0;
  long long contacts_ = 0;
};

}  // namespace topocover::khepera
