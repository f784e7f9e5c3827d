#include "trial_log.h"

#include "topocover/evaluation/path_shape.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <optional>

namespace topocover::cli {

Result<TrialLogSummary> ReadTrialLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{"cannot open the trial log", path};
  TrialLogSummary s;
  bool started = false, ended = false;
  std::optional<std::pair<double, double>> last;
  double odometry_mm = 0;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("type") ||
        !j["type"].is_string()) {
      return Error{"not a trial log line (a JSON object with a \"type\")", path, number};
    }
    const std::string type = j["type"];
    if (type == "start") {
      if (started)
        return Error{"a second \"start\": two trials in one log", path, number};
      started = true;
    } else if (type == "sample" && j.contains("odometry")) {
      const auto& o = j["odometry"];
      if (!o.contains("x_mm") || !o.contains("y_mm") || !o["x_mm"].is_number() ||
          !o["y_mm"].is_number()) {
        return Error{"a sample without odometry x_mm, y_mm", path, number};
      }
      const std::pair<double, double> p{o["x_mm"], o["y_mm"]};
      if (last) odometry_mm += std::hypot(p.first - last->first, p.second - last->second);
      last = p;
      s.odometry_mm.push_back({p.first, p.second});
    } else if (type == "end") {
      if (!j.contains("encoder_path_mm") || !j["encoder_path_mm"].is_number()) {
        return Error{"the \"end\" record has no encoder_path_mm", path, number};
      }
      s.encoder_path_mm = j["encoder_path_mm"];
      s.duration_s = j.value("duration_s", 0.0);
      s.reason = j.value("reason", "");
      s.finished = j.value("finished", false);
      ended = true;
    }
  }
  if (number == 0) return Error{"the trial log is empty", path};
  if (!started) return Error{"no \"start\" record: not a topocover khepera log", path, 1};
  if (!ended) {
    if (!last) return Error{"the log has neither an end record nor sensor samples", path};
    s.partial = true;
    s.encoder_path_mm = odometry_mm;
  }
  return s;
}

Status CheckSameRun(const TrialLogSummary& log, const std::string& log_path,
                    const std::vector<std::optional<Point2d>>& floor_path,
                    double floor_path_mm, const std::string& floor_source,
                    double length_tolerance, double shape_tolerance_mm) {
  const double d = log.encoder_path_mm - floor_path_mm;
  if (!(floor_path_mm > 0) || std::abs(d) > length_tolerance * floor_path_mm) {
    return Error{"the trial log's encoder path (" +
                     std::to_string(std::lround(log.encoder_path_mm)) + " mm) and " +
                     floor_source + "'s path (" +
                     std::to_string(std::lround(floor_path_mm)) +
                     " mm) differ by more than " +
                     std::to_string(std::lround(100 * length_tolerance)) +
                     "%: the log seems to be from another run",
                 log_path};
  }
  if (log.odometry_mm.size() < 2) return OkStatus();
  std::vector<Point2d> seen;
  for (const std::optional<Point2d>& p : floor_path)
    if (p) seen.push_back(*p);
  const std::optional<double> rms = AlignedPathRms(seen, log.odometry_mm);
  if (rms && *rms > shape_tolerance_mm) {
    return Error{"the trial log's odometry and " + floor_source +
                     "'s path do not have the same shape (" +
                     std::to_string(std::lround(*rms)) +
                     " mm RMS apart once aligned, more than " +
                     std::to_string(std::lround(shape_tolerance_mm)) +
                     "): the log seems to be from another run",
                 log_path};
  }
  return OkStatus();
}

}  // namespace topocover::cli
