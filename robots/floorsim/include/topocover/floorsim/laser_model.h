// A laser scanner: a fan of narrow beams from the robot's centre, each the distance
// to the first surface along its line, with Gaussian range noise, quantised to the
// scanner's resolution; a beam with nothing within range returns nothing (a
// max-range return). The defaults are a SICK LMS 200 in its millimetre mode
// (docs/sensors.md).
#pragma once

#include "topocover/floorsim/fan_caster.h"
#include "topocover/floorsim/range_sensor_model.h"

#include <string>

namespace topocover::floorsim {

struct LaserOptions {
  double fov_deg = 180.0;        // centred on the heading
  double resolution_deg = 0.5;   // between beams: fov / resolution + 1 beams
  double max_range_mm = 8000.0;  // farther: no return
  double sigma_mm = 5.0;         // range noise, one standard deviation
  double quantum_mm = 10.0;      // the reported distance's step (0: none)
  bool IsValid(std::string* error) const;
};

class LaserModel final : public RangeSensorModel {
 public:
  explicit LaserModel(const LaserOptions& options = {});
  std::string_view Name() const override { return "laser"; }
  const std::vector<RangeSensorSpec>& Specs() const override { return specs_; }
  void Read(const FloorWorld& world, const Pose2d& pose, std::mt19937_64& rng,
            std::vector<RangeReading>* readings) const override;
  // The noiseless distances along the beams (+infinity beyond range), beam 0 the
  // rightmost.
  void Scan(const FloorWorld& world, const Pose2d& pose,
            std::vector<double>* distances) const;

 private:
  LaserOptions options_;
  FanCaster fan_;
  std::vector<RangeSensorSpec> specs_;
};

}  // namespace topocover::floorsim
