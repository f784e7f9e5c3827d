#include "trial_monitor.h"

#include <memory>

namespace topocover::cli {

void TrialMonitor::Publish(std::string state_json) {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_.swap(state_json);
  ++version_;
}

std::string TrialMonitor::Latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::uint64_t TrialMonitor::Version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}

HttpHandler MonitorHandler(const TrialMonitor& monitor) {
  return [&monitor](const std::string& method, const std::string& path,
                    const std::string&) -> HttpReply {
    if (IsPageRequest(method, path))
      return {200, "text/html; charset=utf-8", std::string(kMonitorHtml)};
    if (method == "GET" && path == "/state")
      return {200, "application/json", monitor.Latest()};
    if (method == "GET" && path == "/events") {
      HttpReply reply;
      auto sent = std::make_shared<std::uint64_t>(0);
      reply.events = [&monitor, sent]() -> std::optional<std::string> {
        const std::uint64_t v = monitor.Version();
        if (v == *sent) return std::nullopt;
        *sent = v;
        return monitor.Latest();
      };
      reply.event_interval_s = kMonitorEventInterval;
      return reply;
    }
    return NotFound();
  };
}

}  // namespace topocover::cli
