#include "topocover/khepera/trial_log.h"

#include "topocover/core/json_text.h"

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
  const std::string line = JsonText(record) + "\n";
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

namespace {
// No trial's lengths come near this (mm): a log's larger values are damage.
constexpr double kMaxLogMm = 1e7;
}  // namespace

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
      // Every record ends in a newline: a last line without one is a record cut by a
      // kill, and what came before is the log.
      if (in.eof() && j.is_discarded()) break;
      return Error{"not a trial log line (a JSON object with a \"type\")", path, number};
    }
    const std::string type = j["type"];
    if (type == "start") {
      if (started)
        return Error{"a second \"start\": two trials in one log", path, number};
      started = true;
    } else if (type == "sample" && j.contains("odometry")) {
      const auto& o = j["odometry"];
      if (!o.is_object() || !o.contains("x_mm") || !o.contains("y_mm") ||
          !o["x_mm"].is_number() || !o["y_mm"].is_number()) {
        return Error{"a sample without odometry x_mm, y_mm (numbers)", path, number};
      }
      const std::pair<double, double> p{o["x_mm"], o["y_mm"]};
      if (!(std::abs(p.first) <= kMaxLogMm && std::abs(p.second) <= kMaxLogMm)) {
        return Error{"a sample's odometry lies more than 1e7 mm from the start", path,
                     number};
      }
      if (last) odometry_mm += std::hypot(p.first - last->first, p.second - last->second);
      last = p;
      s.odometry_mm.push_back({p.first, p.second});
    } else if (type == "end") {
      if (!j.contains("encoder_path_mm") || !j["encoder_path_mm"].is_number()) {
        return Error{"the \"end\" record has no encoder_path_mm", path, number};
      }
      s.encoder_path_mm = j["encoder_path_mm"];
      if (!(s.encoder_path_mm >= 0 && s.encoder_path_mm <= kMaxLogMm)) {
        return Error{"the \"end\" record's encoder_path_mm must be 0 to 1e7 mm", path,
                     number};
      }
      // The optional fields, of their types when present.
      auto wrong = [&](const char* key, bool right) -> std::optional<Error> {
        if (!j.contains(key) || right) return std::nullopt;
        return Error{std::string("the \"end\" record's ") + key + " is of the wrong type",
                     path, number};
      };
      if (auto e = wrong("duration_s",
                         j.contains("duration_s") && j["duration_s"].is_number()))
        return *e;
      if (auto e = wrong("reason", j.contains("reason") && j["reason"].is_string()))
        return *e;
      if (auto e =
              wrong("finished", j.contains("finished") && j["finished"].is_boolean()))
        return *e;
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
