// A coverage trial on a Khepera as a library call: the topological controller with
// the continuous floor's motion on a robot behind a serial port, every exchange,
// sensor sample and state change in the trial log, and a summary of the run
// (`topocover khepera` maps flags onto KheperaTrialOptions).
#pragma once

#include "topocover/controller/floor_motion.h"
#include "topocover/controller/topological_coverage.h"
#include "topocover/evaluation/arena_floor.h"
#include "topocover/khepera/khepera_robot.h"
#include "topocover/khepera/serial_transport.h"
#include "topocover/khepera/trial_log.h"

#include "run_record.h"
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <atomic>
#include <functional>
#include <optional>
#include <string>

namespace topocover::cli {

class TrialMonitor;

struct KheperaTrialOptions {
  std::string port;  // what the transport was opened on, for the log and the record
  // The longest reply, N at 9600 baud, takes about 52 ms: a lost one is noticed (and
  // the command sent again) before the robot has moved far. At 3% lost replies, six
  // losses in a row: about 1e-9.
  khepera::SerialOptions serial{9600, 0.15, 5};
  khepera::KheperaRobotOptions robot;
  // Strips one body diameter apart (strip_step 0); no clearance cell (the IR sensors
  // see less than one cell beyond the next); a reading names cells within 35 mm of it;
  // one free view more than named clears an obstacle; a bump does not end the run.
  TopologicalCoverageOptions controller = [] {
    TopologicalCoverageOptions o;
    o.clearance_cells = 0;
    o.range_tolerance = 35;
    o.free_views_to_clear = 1;
    o.continue_after_bump = true;
    return o;
  }();
  // Walls crept up to within 3 mm; obstacles that block a strip bypassed.
  FloorMotionOptions motion = [] {
    FloorMotionOptions o;
    o.approach_gap = 3;
    o.bypass_obstacles = true;
    return o;
  }();
  long long max_steps = 20000;  // controller steps
  bool keep_record = false;     // build the run record for the viewer

  // The error names the part at fault ("serial", "robot", "controller", "motion").
  bool IsValid(std::string* error) const;
};

// What the trial reports while it runs, about once a second.
struct KheperaTrialProgress {
  double elapsed_s = 0;
  double encoder_path_mm = 0;
  long long steps = 0;
  std::string state, behaviour;

  std::string Line() const;  // "  12.0 s      340 mm  step    57  normal / strip"
};

struct KheperaTrialSummary {
  std::string reason;  // why the run ended, in words
  bool finished = false;
  bool motors_stopped = false;
  long long steps = 0;
  double encoder_path_mm = 0;
  double duration_s = 0;
  khepera::TransportStats link;
  long long malformed_replies = 0;
  long long suspicious_encoder_reads = 0;
  long long contacts = 0;
  FloorMotionSummary motion;
  long long obstacles_cleared = 0;
  std::string state;
  std::size_t map_nodes = 0;
  std::size_t map_edges = 0;
  TopologicalCoverageSummary controller;  // cells, landmarks, travels

  nlohmann::json ToJson() const;  // the trial log's "end" line without its "type"
  std::string BriefReport() const;
};

// The robot's odometry at one of its sensor readings: in its start frame (mm,
// radians), t on the host's clock since the trial began.
struct OdometrySample {
  double t_s = 0;
  Pose2d pose;
};

struct KheperaTrialResult {
  KheperaTrialSummary summary;
  std::optional<RunRecord> record;  // with keep_record: the belief, map and trace
  std::vector<OdometrySample> odometry;
};

// The trial's run metrics from its own odometry (docs/khepera.md, "Run metrics"):
// the odometry placed on the arena's floor at the arena's `start` pose, and measured
// as `topocover metrics` measures a path (C, L, C(t), productive and transit path,
// overlap, turns), a disc footprint of the robot's body and strips one body apart.
// An estimate: it holds the odometry's drift. The JSON has the keys of
// PathRunEvaluation::ToJson and "metrics_source": "odometry". Errors name
// `arena_source` when the arena has no start, or the path does not fit it. With the
// floor's heat map (evaluate's heat_map.png).
struct OdometryMetrics {
  nlohmann::json json;
  cv::Mat heat_map;  // the passes over the floor and the floor left uncovered (BGR)
};
Result<OdometryMetrics> OdometryRunMetrics(const std::vector<OdometrySample>& odometry,
                                          const ArenaFloor& arena,
                                          const std::string& arena_source,
                                          double robot_diameter_mm, double dx_mm);

// Runs the trial on a transport opened with options.serial until coverage is
// complete, the controller fails, the step budget ends, `cancel` is set (stop_reason
// names why) or the link is lost; the motors are stopped in every case. An error only
// when the options are invalid or the robot does not answer (the log's "end" line
// says so too). `monitor`, when given, gets the trial's state as it goes and at the
// end (trial_monitor.h).
Result<KheperaTrialResult> RunKheperaTrial(
    const KheperaTrialOptions& options, khepera::SerialTransport& transport,
    khepera::TrialLogWriter& log, const std::atomic<bool>* cancel,
    std::function<std::string()> stop_reason,
    std::function<void(const KheperaTrialProgress&)> progress,
    TrialMonitor* monitor = nullptr);

}  // namespace topocover::cli
