// The grid simulator's sensors on the continuous floor: eight sectors 45 degrees wide
// tiling the circle round the robot's centre, each reading the exact distance to the
// nearest surface point within it and its range, without noise (an ideal sensor, the
// reference the others are measured against).
#pragma once

#include "topocover/floorsim/range_sensor_model.h"

#include <string>

namespace topocover::floorsim {

struct IdealSectorOptions {
  double range_mm = 550.0;  // the grid's 10 cells of a Khepera's 55 mm
  bool IsValid(std::string* error) const;
};

class IdealSectorModel final : public RangeSensorModel {
 public:
  explicit IdealSectorModel(const IdealSectorOptions& options = {});
  std::string_view Name() const override { return "grid"; }
  const std::vector<RangeSensorSpec>& Specs() const override { return specs_; }
  void Read(const FloorWorld& world, const Pose2d& pose, std::mt19937_64& rng,
            std::vector<RangeReading>* readings) const override;

 private:
  IdealSectorOptions options_;
  std::vector<RangeSensorSpec> specs_;
};

}  // namespace topocover::floorsim
