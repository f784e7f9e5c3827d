// A coverage run on the continuous floor as a library call: an arena, a disc robot
// carrying one sensor type (laser, sonar, infra-red or the grid's ideal sectors),
// the topological controller with the continuous floor's motion and the Khepera
// trials' settings, and the run's C and L from the body's true path measured as
// `topocover metrics` measures one (`topocover sim --arena` maps flags onto
// FloorSimOptions).
#pragma once

#include "topocover/controller/floor_motion.h"
#include "topocover/controller/run_loop.h"
#include "topocover/controller/topological_coverage.h"
#include "topocover/floorsim/floor_robot.h"
#include "topocover/floorsim/ideal_sector_model.h"
#include "topocover/floorsim/infrared_model.h"
#include "topocover/floorsim/laser_model.h"
#include "topocover/floorsim/sonar_model.h"

#include "run_record.h"
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>

namespace topocover::cli {

// The sensor types, as --sensor names them.
inline constexpr const char* kFloorSensorNames[] = {"laser", "sonar", "ir", "grid"};

struct FloorSensorOptions {
  std::string type = "ir";
  floorsim::LaserOptions laser;
  floorsim::SonarOptions sonar;
  floorsim::InfraredOptions ir;
  floorsim::IdealSectorOptions grid;
  bool IsValid(std::string* error) const;
};

// The model of that type.
std::unique_ptr<floorsim::RangeSensorModel> MakeSensorModel(
    const FloorSensorOptions& options);

struct FloorSimOptions {
  // An environment in `units mm` with a `start`, or one in cells with `cell_mm`
  // (every coordinate scaled; the start at its cell's centre, else the southernmost,
  // then westernmost, cell centre where the body fits), or an occupancy image (.png,
  // .pgm) or ROS map YAML (.yaml, .yml) read into cells of `map_cell_m` metres (as
  // `topocover sim --map` reads one) whose obstacle cells' edges become walls, each
  // cell `cell_mm` on the floor.
  std::string arena_file;
  std::optional<double> cell_mm;
  double map_resolution_m = 0.05;  // an image's metres per pixel
  double map_cell_m = 0.055;       // the cells it is read into
  FloorSensorOptions sensor;
  floorsim::FloorRobotOptions robot;
  // The Khepera trials' controller and motion settings (KheperaTrialOptions).
  TopologicalCoverageOptions controller;
  FloorMotionOptions motion;
  long long max_steps = 20000;  // controller steps
  // C(t)'s clock: the wheels at a Khepera's cruising speed (moves and turns).
  double speed_mm_s = 40.0;
  FloorSimOptions();
  bool IsValid(std::string* error) const;
};

struct FloorSimResult {
  std::string reason;  // why the run ended, in words
  bool finished = false;
  long long steps = 0;
  long long contacts = 0;  // moves stopped by the body touching a surface
  long long senses = 0;
  FloorMotionSummary motion;
  TopologicalCoverageSummary controller;
  double seconds = 0;  // the run's wall time, the metrics' excluded
  // `topocover metrics`' keys for the true path (metrics_source "truth"), with the
  // run's own: sensor, contacts, steps, finished, reason.
  nlohmann::json json;
  cv::Mat heat_map;             // the passes over the floor and what was left (BGR)
  RunRecord record;             // for the viewer
  std::vector<Pose2d> truth;    // the body's poses, floor mm
  std::vector<double> times_s;  // theirs, on C(t)'s clock
};

// Errors name the arena file (not in mm, no start, the start not on free floor) or
// the option at fault.
Result<FloorSimResult> RunFloorSim(const FloorSimOptions& options);

// DIR/run.json, report.html (the viewer), metrics.json, heat_map.png, truth.csv.
Status WriteFloorSimFolder(const std::string& dir, const FloorSimResult& result);

}  // namespace topocover::cli
