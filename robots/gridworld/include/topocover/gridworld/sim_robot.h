// The simulated robot: a circle one cell across that occupies one cell, moves one
// cell at a time along its heading, and turns in place by 90 degrees. A forward
// move into a cell it may not stand on is not executed and counts as a bump.
#pragma once

#include "topocover/controller/robot.h"
#include "topocover/core/grid.h"
#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/sector_stencil.h"

#include <cstdint>
#include <vector>

namespace topocover {

struct SimRobotOptions {
  // Sensor range in cells, centre to centre (the thesis's default: 10).
  double sensor_range_cells = 10.0;

  bool IsValid(std::string* error) const;
};

struct MotionCounters {
  long long forward_moves = 0;  // cells actually moved (||Pa||)
  long long turns = 0;          // 90-degree turns
  long long bumps = 0;          // forward moves refused
  long long commands = 0;       // every motion command (steps)
};

class SimRobot final : public Robot {
 public:
  // `world` must outlive the robot.
  SimRobot(const GridWorld& world, const SimRobotOptions& options = {});

  const RobotDescription& Description() const override { return description_; }
  void Sense(std::vector<RangeReading>* readings) override;
  Pose2d Odometry() const override;
  MotionOutcome Forward(double distance) override;
  MotionOutcome TurnLeft() override;
  MotionOutcome TurnRight() override;
  bool LastMoveBumped() const override { return last_bumped_; }

  // Ground truth, for the simulator's own records (never for a controller).
  CellIndex cell() const { return cell_; }
  Heading heading() const { return heading_; }
  const Grid<std::uint32_t>& visits() const { return visits_; }
  const MotionCounters& counters() const { return counters_; }

 private:
  const GridWorld& world_;
  SectorStencil stencil_;
  RobotDescription description_;
  CellIndex cell_;
  Heading heading_;
  Grid<std::uint32_t> visits_;
  MotionCounters counters_;
  bool last_bumped_ = false;
};

}  // namespace topocover
