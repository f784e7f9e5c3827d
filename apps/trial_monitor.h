// The live monitor of a Khepera trial (`topocover khepera --monitor-port N`): the
// trial publishes its state as it goes (a snapshot at most every
// kMonitorPublishInterval of the host's clock, and one at the end), and a page on
// 127.0.0.1 shows it: the belief and the map as they grow, the robot's pose and path,
// the coverage so far, the state and behaviour, the link's health. The trial only
// swaps a string under a lock: it never waits on a browser, slow or absent.
#pragma once

#include "local_server.h"

#include <cstdint>
#include <mutex>
#include <string>

namespace topocover::cli {

inline constexpr double kMonitorPublishInterval = 0.1;  // s
inline constexpr double kMonitorEventInterval = 0.25;   // s: four updates a second

class TrialMonitor {
 public:
  // The latest state, one line of JSON (docs/khepera.md, "Live monitor").
  void Publish(std::string state_json);
  std::string Latest() const;  // "{}" before the first
  std::uint64_t Version() const;

 private:
  mutable std::mutex mutex_;
  std::string latest_ = "{}";
  std::uint64_t version_ = 0;
};

// GET / (the page), GET /state (the latest state as JSON), GET /events (the state as
// server-sent events, each new one once, every kMonitorEventInterval); 404 otherwise.
HttpHandler MonitorHandler(const TrialMonitor& monitor);

// The page's template (apps/web/monitor.html, embedded at build time).
extern const std::string_view kMonitorHtml;

}  // namespace topocover::cli
