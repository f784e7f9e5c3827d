// A ring of ultrasonic transducers. Each sends a cone of sound; the first echo that
// comes back within the cone is its reading. A smooth surface sends the sound back
// only where it meets it nearly square on (incidence within the critical angle):
// beyond, the sound glances off (a specular miss), and with `multipath` it may come
// back off a second surface, read as the whole way there (the two legs' sum). Range
// noise grows with the distance. The defaults are a ring of 16 Polaroid 6500
// transducers (docs/sensors.md).
#pragma once

#include "topocover/floorsim/fan_caster.h"
#include "topocover/floorsim/range_sensor_model.h"

#include <string>

namespace topocover::floorsim {

struct SonarOptions {
  int count = 16;                // transducers, evenly round the ring, the first ahead
  double ring_radius_mm = 27.5;  // from the robot's centre (on a Khepera's rim)
  double cone_deg = 30.0;        // the beam's full width
  double min_range_mm = 150.0;   // nearer echoes come back as this (the blanking)
  double max_range_mm = 6000.0;  // farther: no echo
  double critical_angle_deg = 15.0;
  double noise_fraction = 0.01;  // range noise, one standard deviation, per mm read
  bool multipath = false;
  int rays_per_cone = 31;  // the cone sampled by rays evenly across it
  bool IsValid(std::string* error) const;
};

class SonarModel final : public RangeSensorModel {
 public:
  explicit SonarModel(const SonarOptions& options = {});
  std::string_view Name() const override { return "sonar"; }
  const std::vector<RangeSensorSpec>& Specs() const override { return specs_; }
  void Read(const FloorWorld& world, const Pose2d& pose, std::mt19937_64& rng,
            std::vector<RangeReading>* readings) const override;
  // Transducer `k`'s noiseless first echo, from the transducer (not the robot's
  // centre); nullopt when none comes back within range.
  std::optional<double> Echo(const FloorWorld& world, const Pose2d& pose, int k) const;

 private:
  SonarOptions options_;
  FanCaster fan_;  // a cone's rays
  std::vector<RangeSensorSpec> specs_;
};

}  // namespace topocover::floorsim
