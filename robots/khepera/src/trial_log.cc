#include "topocover/khepera/trial_log.h"

#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <utility>

namespace topocover::khepera {
namespace {

nlohmann::json Distances(const std::vector<RangeReading>& r) {
  nlohmann::json a = nlohmann::json::array();
  for (const RangeReading& x : r)
    a.push_back(x.distance ? nlohmann::json(*x.distance) : nlohmann::json(nullptr));
  return a;
}

}  // namespace

std::string Printable(const std::string& line) {
  std::string out;
  for (unsigned char c : line) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += fmt::format("\\x{:02x}", c);
    }
  }
  return out;
}

TrialLogWriter::~TrialLogWriter() {
  if (file_) std::fclose(file_);
}

Status TrialLogWriter::Open(const std::string& path) {
  if (path.empty()) return OkStatus();
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) return Error{"cannot write the trial log", path};
  return OkStatus();
}

void TrialLogWriter::Write(const nlohmann::json& record) {
  if (!file_) return;
  const std::string line = record.dump() + "\n";
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fflush(file_);
}

nlohmann::json TrialLogWriter::Exchange(const ExchangeRecord& r) {
  nlohmann::json j = {{"type", "exchange"},     {"t", r.start_s},
                      {"dt", r.duration_s},     {"command", r.command},
                      {"attempts", r.attempts}, {"dropped_lines", r.dropped_lines}};
  if (r.reply) {
    j["reply"] = Printable(*r.reply);
  } else {
    j["error"] = Printable(r.error);
  }
  return j;
}

nlohmann::json TrialLogWriter::Sample(double t_s, const KheperaRobot::SensorSample& s) {
  return {{"type", "sample"},
          {"t", t_s},
          {"raw", s.raw},
          {"distance_mm", Distances(s.distances)},
          {"odometry",
           {{"x_mm", s.odometry.x},
            {"y_mm", s.odometry.y},
            {"theta_rad", s.odometry.theta}}}};
}

nlohmann::json TrialLogWriter::State(double t_s, long long step, std::string_view state,
                                     std::string_view behaviour,
                                     const std::string& note) {
  return {{"type", "state"},
          {"t", t_s},
          {"step", step},
          {"state", std::string(state)},
          {"behaviour", std::string(behaviour)},
          {"note", note}};
}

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

}  // namespace topocover::khepera
