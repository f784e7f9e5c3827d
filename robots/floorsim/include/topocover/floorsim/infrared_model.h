// The Khepera's eight infra-red proximity sensors: their mounting, the published
// reading-versus-distance curve, a +/-20 degree field sampled by five rays,
// multiplicative noise, and the surface's reflectivity scaling the light sent back.
// One model, shared: the Khepera emulator reads its sensors through it, and a robot
// on the continuous floor carrying infra-red sensors reads them as a Khepera
// driver does (the reading turned back into a distance through the same curve).
#pragma once

#include "topocover/floorsim/range_sensor_model.h"

#include <array>
#include <optional>
#include <string>

namespace topocover::floorsim {

struct InfraredOptions {
  double noise = 0.05;        // each reading times (1 + N(0, noise))
  double reflectivity = 1.0;  // of every surface, relative to the curve's white one
  // What a driver makes of a reading (KheperaRobotOptions' defaults): at or below
  // `ambient_reading`, nothing; a field `half_width_deg` wide reaching `range_mm`
  // beyond the sensor.
  int ambient_reading = 120;
  double half_width_deg = 20.0;
  double range_mm = 50.0;
  bool IsValid(std::string* error) const;
};

class InfraredModel final : public RangeSensorModel {
 public:
  explicit InfraredModel(const InfraredOptions& options = {});
  std::string_view Name() const override { return "ir"; }
  const std::vector<RangeSensorSpec>& Specs() const override { return specs_; }
  void Read(const FloorWorld& world, const Pose2d& pose, std::mt19937_64& rng,
            std::vector<RangeReading>* readings) const override;

  // The eight raw readings (0 to 1023) of a robot at `pose`.
  std::array<int, 8> Raw(const FloorWorld& world, const Pose2d& pose,
                         std::mt19937_64& rng) const;

  // Sensor mounting, robot frame (mm, x forward, y left) and heading, in read-out
  // order (reference section 6).
  static const std::array<Pose2d, 8>& SensorPoses();
  // The reading for a white surface at `distance_mm` from the sensor.
  static double Response(double distance_mm);
  // The distance from the sensor a reading means on the curve; nullopt at or below
  // `ambient`.
  static std::optional<double> ReadingToDistance(int reading, int ambient);
  // The same from the robot's centre, along sensor `k`'s heading.
  static std::optional<double> CentreDistance(int k, int reading, int ambient);
  // The fields a Khepera driver describes: sensor k's heading, `half_width_deg`, its
  // offset along the heading plus `range_mm`, its offset to the left.
  static std::vector<RangeSensorSpec> KheperaSpecs(double half_width_deg,
                                                   double range_mm);

 private:
  InfraredOptions options_;
  std::vector<RangeSensorSpec> specs_;
};

}  // namespace topocover::floorsim
