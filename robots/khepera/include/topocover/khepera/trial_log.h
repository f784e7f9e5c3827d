// A Khepera trial's log (JSON lines, docs/khepera.md): one object a line, each with
// a "type": "start" (the settings), "exchange" (a command and its reply on the
// link), "sample" (raw sensor values, distances and odometry), "state" (the
// controller's state and behaviour changes), "end" (how it ended, the counts).
// Written as the trial runs, flushed line by line, so a run killed at any moment
// leaves a valid log of everything up to then; read back for the metrics.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"
#include "topocover/khepera/khepera_robot.h"
#include "topocover/khepera/serial_transport.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace topocover::khepera {

class TrialLogWriter {
 public:
  TrialLogWriter() = default;
  TrialLogWriter(const TrialLogWriter&) = delete;
  TrialLogWriter& operator=(const TrialLogWriter&) = delete;
  ~TrialLogWriter();

  // An empty path: nothing is written.
  Status Open(const std::string& path);
  void Write(const nlohmann::json& record);

  // The records other than start and end, stamped `t_s` seconds into the trial.
  static nlohmann::json Exchange(const ExchangeRecord& r);
  static nlohmann::json Sample(double t_s, const KheperaRobot::SensorSample& s);
  static nlohmann::json State(double t_s, long long step, std::string_view state,
                              std::string_view behaviour, const std::string& note);

 private:
  std::FILE* file_ = nullptr;
};

// A line as the log shows it: printable ASCII as is, any other byte (garbage on the
// link) as \xNN, so every log line stays valid JSON and shows what came.
std::string Printable(const std::string& line);

struct TrialLogSummary {
  double encoder_path_mm = 0.0;
  double duration_s = 0.0;
  std::string reason;     // why the trial ended; empty when the log has no end
  bool finished = false;  // coverage complete
  bool partial = false;   // no end record (a killed run): the path is summed from
                          // the sensor samples' odometry
  // The odometry of the sensor samples, in the robot's start frame (empty in a log
  // reduced to its start, state and end records).
  std::vector<Point2d> odometry_mm;
};

// Errors name the file and the line. A last line cut short (no newline, not JSON: the
// run was killed while writing it) ends the log there, as a log without its end.
Result<TrialLogSummary> ReadTrialLog(const std::string& path);

}  // namespace topocover::khepera
