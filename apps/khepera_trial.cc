#include "khepera_trial.h"

#include "topocover/controller/run_loop.h"
#include "topocover/core/json_text.h"
#include "topocover/evaluation/evaluate_path.h"

#include "run_json.h"
#include "trial_monitor.h"
#include <fmt/core.h>

#include <array>
#include <cctype>
#include <chrono>
#include <memory>
#include <numbers>
#include <set>
#include <tuple>

namespace topocover::cli {
namespace {

// What the trial records at each step: the controller's log lines into the trial
// log, the trace for the viewer, the progress; and what stops it (the cancel flag,
// the link lost).
class TrialObserver final : public RunObserver {
 public:
  TrialObserver(const TopologicalCoverage& controller, const khepera::KheperaRobot& robot,
                khepera::TrialLogWriter& log, std::function<double()> elapsed, double dx,
                bool keep_trace, const std::atomic<bool>* cancel,
                std::function<std::string()> stop_reason,
                std::function<void(const KheperaTrialProgress&)> progress,
                TrialMonitor* monitor, std::function<nlohmann::json()> counts,
                std::string port)
      : controller_(controller),
        robot_(robot),
        log_(log),
        elapsed_(std::move(elapsed)),
        dx_(dx),
        keep_trace_(keep_trace),
        cancel_(cancel),
        stop_reason_(std::move(stop_reason)),
        progress_(std::move(progress)),
        monitor_(monitor),
        counts_(std::move(counts)),
        port_(std::move(port)) {
    Record(0);
  }

  void AfterStep(PlannerStatus) override {
    ++steps_;
    Record(steps_);
    for (; logged_ < controller_.log().size(); ++logged_) {
      const ControllerLogEntry& e = controller_.log()[logged_];
      log_.Write(khepera::TrialLogWriter::State(elapsed_(), e.step, ToString(e.state),
                                                ToString(e.behaviour), e.note));
    }
    if (monitor_ && elapsed_() - last_publish_ >= kMonitorPublishInterval) Publish("");
    if (counts_ && keep_trace_) NoteLinkAndEvents();
    if (progress_ && elapsed_() - last_progress_ >= 1.0) {
      last_progress_ = elapsed_();
      progress_({last_progress_, robot_.encoder_distance_mm(), steps_,
                 std::string(controller_.State()), std::string(controller_.Behaviour())});
    }
  }
  std::string StopReason() const override {
    if (cancel_ && *cancel_) return stop_reason_ ? stop_reason_() : "stopped";
    if (robot_.link_error()) return "link error: " + robot_.link_error()->ToString();
    return {};
  }

  const std::vector<TraceEntry>& trace() const { return trace_; }
  // Per second of the host's clock: t, commands, retries, timeouts.
  const std::vector<std::array<double, 4>>& link_health() const { return link_health_; }
  // Contacts and bypasses as they happened: the step, "contact" or "bypass", and the
  // map cell the robot stood in then.
  struct Event {
    long long step;
    std::string kind;
    CellIndex cell;
  };
  const std::vector<Event>& events() const { return events_; }

  // The monitor's snapshot (docs/khepera.md, "Live monitor"); `end_reason` non-empty
  // at the end.
  void Publish(const std::string& end_reason) {
    if (!monitor_ || !controller_.belief()) return;
    last_publish_ = elapsed_();
    const RunRecord r = BeliefRunRecord(controller_, trace_, port_);
    const Pose2d p = robot_.Odometry();
    nlohmann::json j = counts_ ? counts_() : nlohmann::json::object();
    j["step"] = steps_;
    j["t_s"] = last_publish_;
    j["finished"] = !end_reason.empty();
    j["reason"] = end_reason;
    j["state"] = std::string(controller_.State());
    j["behaviour"] = std::string(controller_.Behaviour());
    j["pose"] = {{"x", p.x}, {"y", p.y}, {"theta", p.theta}};
    j["encoder_path_mm"] = robot_.encoder_distance_mm();
    j["world"] = {
        {"width", r.world.width}, {"height", r.world.height}, {"cells", r.world.cells}};
    // The coverage so far, in map cells: those stood on over the reachable safe cells
    // the belief knows.
    long long reachable = 0;
    for (std::size_t k = 0; k < r.world.cells.size();) {
      const char c = r.world.cells[k];
      std::size_t e = k + 1;
      while (e < r.world.cells.size() &&
             std::isdigit(static_cast<unsigned char>(r.world.cells[e])))
        ++e;
      if (c == 'r') reachable += std::stoll(r.world.cells.substr(k + 1, e - k - 1));
      k = e;
    }
    std::set<std::pair<long long, long long>> visited;
    nlohmann::json path = nlohmann::json::array();
    for (const RunTraceStep& t : r.trace) {
      visited.insert({t.x, t.y});
      path.push_back({t.x, t.y});
    }
    j["coverage"] = {{"cells_visited", visited.size()},
                     {"cells_reachable", reachable},
                     {"fraction", reachable > 0 ? static_cast<double>(visited.size()) /
                                                      static_cast<double>(reachable)
                                                : 0.0}};
    j["path"] = std::move(path);
    const RunTraceStep& last = r.trace.back();
    j["cell"] = {{"x", last.x}, {"y", last.y}, {"heading", last.heading}};
    nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
    for (const RunMapNode& n : r.map->nodes)
      nodes.push_back(
          {{"id", n.id}, {"tag", n.tag}, {"kind", n.kind}, {"x", n.x}, {"y", n.y}});
    for (const RunMapEdge& e : r.map->edges)
      edges.push_back({{"source", e.source}, {"target", e.target}, {"kind", e.kind}});
    j["map"] = {{"nodes", std::move(nodes)}, {"edges", std::move(edges)}};
    monitor_->Publish(JsonText(j));
  }

 private:
  void NoteLinkAndEvents() {
    const nlohmann::json c = counts_();
    const double t = elapsed_();
    if (link_health_.empty() || t - link_health_.back()[0] >= 1.0) {
      link_health_.push_back({t, c.at("commands").get<double>(),
                              c.at("retries").get<double>(),
                              c.at("timeouts").get<double>()});
    }
    for (const auto& [kind, key, seen] :
         {std::tuple{"contact", "contacts", &contacts_seen_},
          std::tuple{"bypass", "bypasses", &bypasses_seen_}}) {
      const long long now = c.at(key).get<long long>();
      for (; *seen < now; ++*seen) events_.push_back({steps_, kind, trace_.back().cell});
    }
  }

  void Record(long long step) {
    if (!keep_trace_) return;
    trace_.push_back(TraceEntryAt(controller_, robot_.Odometry(), dx_, step));
  }

  const TopologicalCoverage& controller_;
  const khepera::KheperaRobot& robot_;
  khepera::TrialLogWriter& log_;
  std::function<double()> elapsed_;
  double dx_;
  bool keep_trace_;
  const std::atomic<bool>* cancel_;
  std::function<std::string()> stop_reason_;
  std::function<void(const KheperaTrialProgress&)> progress_;
  std::vector<TraceEntry> trace_;
  TrialMonitor* monitor_;
  std::function<nlohmann::json()> counts_;
  std::string port_;
  std::size_t logged_ = 0;
  long long steps_ = 0;
  double last_progress_ = 0;
  double last_publish_ = -1e9;
  std::vector<std::array<double, 4>> link_health_;
  std::vector<Event> events_;
  long long contacts_seen_ = 0, bypasses_seen_ = 0;
};

}  // namespace

bool KheperaTrialOptions::IsValid(std::string* error) const {
  std::string why;
  auto fail = [&](const char* part) {
    if (error) *error = std::string(part) + ": " + why;
    return false;
  };
  if (!serial.IsValid(&why)) return fail("serial");
  if (!robot.IsValid(&why)) return fail("robot");
  if (!controller.IsValid(&why)) return fail("controller");
  if (!motion.IsValid(&why)) return fail("motion");
  if (max_steps < 1) {
    why = "the step budget must be at least 1";
    return fail("controller");
  }
  return true;
}

std::string KheperaTrialProgress::Line() const {
  return fmt::format("{:7.1f} s  {:8.0f} mm  step {:5d}  {} / {}      ", elapsed_s,
                     encoder_path_mm, steps, state, behaviour);
}

nlohmann::json KheperaTrialSummary::ToJson() const {
  return {{"reason", khepera::Printable(reason)},
          {"finished", finished},
          {"motors_stopped", motors_stopped},
          {"steps", steps},
          {"encoder_path_mm", encoder_path_mm},
          {"duration_s", duration_s},
          {"commands", link.commands},
          {"retries", link.retries},
          {"timeouts", link.timeouts},
          {"dropped_lines", link.dropped_lines},
          {"malformed_replies", malformed_replies},
          {"suspicious_encoder_reads", suspicious_encoder_reads},
          {"contacts", contacts},
          {"approaches", motion.approaches},
          {"wall_follows", motion.wall_follows},
          {"band_passes", motion.band_passes},
          {"bypasses", motion.bypasses},
          {"bypasses_abandoned", motion.bypasses_abandoned},
          {"contour_moves", motion.contour_moves},
          {"contour_contacts", motion.contour_contacts},
          {"off_line_contacts", motion.off_line_contacts},
          {"joins", motion.joins},
          {"join_contacts", motion.join_contacts},
          {"path_by_part_mm", PathPartsJson(controller.path)},
          {"obstacles_cleared", obstacles_cleared},
          {"state", state},
          {"map_nodes", map_nodes},
          {"map_edges", map_edges},
          {"controller",
           {{"cells", controller.cells},
            {"splits", controller.splits},
            {"merges", controller.merges},
            {"travels", controller.travels},
            {"frontier_recoveries", controller.frontier_recoveries},
            {"probes", controller.probes}}}};
}

std::string KheperaTrialSummary::BriefReport() const {
  std::string out = fmt::format("topocover khepera: {}\n", reason);
  out += fmt::format("  encoder path ||Pa||   {:9.1f} mm\n", encoder_path_mm);
  out += fmt::format("  duration              {:9.1f} s\n", duration_s);
  out += fmt::format("  steps                 {:9d}\n", steps);
  out += fmt::format("  commands / retries / timeouts  {} / {} / {}\n", link.commands,
                     link.retries, link.timeouts);
  out += fmt::format("  motors                {}\n",
                     motors_stopped ? "stopped (D,0,0)" : "NOT confirmed stopped");
  return out;
}

Result<KheperaTrialResult> RunKheperaTrial(
    const KheperaTrialOptions& o, khepera::SerialTransport& transport,
    khepera::TrialLogWriter& log, const std::atomic<bool>* cancel,
    std::function<std::string()> stop_reason,
    std::function<void(const KheperaTrialProgress&)> progress, TrialMonitor* monitor) {
  if (std::string why; !o.IsValid(&why)) return Error{why, ""};
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  log.Write({{"type", "start"},
             {"port", o.port},
             {"baud", o.serial.baud},
             {"strip_step_mm", o.controller.strip_step},
             {"clearance_cells", o.controller.clearance_cells},
             {"range_tolerance_mm", o.controller.range_tolerance},
             {"free_views_to_clear", o.controller.free_views_to_clear}});
  transport.SetObserver([&](const khepera::ExchangeRecord& r) {
    log.Write(khepera::TrialLogWriter::Exchange(r));
  });
  Result<std::unique_ptr<khepera::KheperaRobot>> connected =
      khepera::KheperaRobot::Connect(&transport, o.robot);
  if (!connected) {
    log.Write(
        {{"type", "end"}, {"reason", khepera::Printable(connected.error().ToString())}});
    return Error{"cannot talk to the robot: " + connected.error().ToString(), o.port};
  }
  khepera::KheperaRobot& robot = **connected;
  robot.SetCancelFlag(cancel);
  KheperaTrialResult result;
  robot.SetSampleObserver([&](const khepera::KheperaRobot::SensorSample& s) {
    const double t = elapsed();
    log.Write(khepera::TrialLogWriter::Sample(t, s));
    result.odometry.push_back({t, s.odometry});
  });

  auto floor_motion = std::make_unique<FloorMotion>(o.motion);
  const FloorMotion& motion = *floor_motion;
  TopologicalCoverage controller(o.controller, std::move(floor_motion));
  const double dx =
      o.controller.strip_step > 0 ? o.controller.strip_step : o.robot.body_diameter_mm;
  auto counts = [&]() -> nlohmann::json {
    const khepera::TransportStats link = transport.stats();
    return {{"commands", link.commands},
            {"retries", link.retries},
            {"timeouts", link.timeouts},
            {"contacts", controller.summary().contacts + motion.summary().contacts},
            {"bypasses", motion.summary().bypasses}};
  };
  TrialObserver observer(controller, robot, log, elapsed, dx, o.keep_record || monitor,
                         cancel, std::move(stop_reason), std::move(progress), monitor,
                         counts, o.port);
  RunLoopOptions loop;
  loop.max_steps = o.max_steps;
  const RunLoopResult end = RunPlanner(controller, robot, loop, observer);
  // Whatever ended the run, the motors stop (the link may be gone: then it fails).
  const Status stopped = robot.Stop();

  KheperaTrialSummary& s = result.summary;
  s.reason = RunEndReason(end, o.max_steps);
  s.finished = end.end == RunEnd::kFinished;
  s.motors_stopped = stopped.ok();
  s.steps = end.calls;
  s.encoder_path_mm = robot.encoder_distance_mm();
  s.duration_s = elapsed();
  s.link = transport.stats();
  s.malformed_replies = robot.malformed_replies();
  s.suspicious_encoder_reads = robot.suspicious_counts();
  s.contacts = controller.summary().contacts + motion.summary().contacts;
  s.motion = motion.summary();
  s.obstacles_cleared =
      controller.belief() ? controller.belief()->cleared_obstacles() : 0;
  s.state = std::string(controller.State());
  s.map_nodes = controller.map().NodeCount();
  s.map_edges = controller.map().EdgeCount();
  s.controller = controller.summary();
  nlohmann::json end_line = s.ToJson();
  end_line["type"] = "end";
  log.Write(end_line);
  observer.Publish(s.reason);
  if (o.keep_record && controller.belief()) {
    result.record = BeliefRunRecord(controller, observer.trace(), o.port);
    result.record->summary = s.ToJson();
    // The trial's course for its report: the link's health over time and where the
    // contacts and bypasses happened (in the record's world cells).
    nlohmann::json health = {{"t_s", nlohmann::json::array()},
                             {"commands", nlohmann::json::array()},
                             {"retries", nlohmann::json::array()},
                             {"timeouts", nlohmann::json::array()}};
    for (const auto& [t, commands, retries, timeouts] : observer.link_health()) {
      health["t_s"].push_back(t);
      health["commands"].push_back(commands);
      health["retries"].push_back(retries);
      health["timeouts"].push_back(timeouts);
    }
    result.record->summary["link_health"] = std::move(health);
    const RunTraceStep& first = result.record->trace.front();
    const CellIndex o_cell{first.x - observer.trace().front().cell.i,
                           first.y - observer.trace().front().cell.j};
    nlohmann::json events = nlohmann::json::array();
    for (const TrialObserver::Event& e : observer.events()) {
      events.push_back({{"step", e.step},
                        {"kind", e.kind},
                        {"x", e.cell.i + o_cell.i},
                        {"y", e.cell.j + o_cell.j}});
    }
    result.record->summary["events"] = std::move(events);
  }
  return result;
}

Result<OdometryMetrics> OdometryRunMetrics(const std::vector<OdometrySample>& odometry,
                                           const ArenaFloor& arena,
                                           const std::string& arena_source,
                                           double robot_diameter_mm, double dx_mm) {
  if (!arena.arena.start) {
    return Error{
        "the arena names no start pose: the trial's odometry cannot be placed "
        "on its floor",
        arena_source};
  }
  PathRunInputs in;
  in.path_source = "the trial's odometry";
  in.path_kind = "odometry";
  for (const OdometrySample& o : odometry) {
    in.path_mm.push_back(FromFrame(*arena.arena.start, Point2d{o.pose.x, o.pose.y}));
    in.times_s.push_back(o.t_s);
  }
  PathRunOptions options;
  options.footprint.diameter_mm = robot_diameter_mm;
  options.dx_mm = dx_mm;
  Result<PathRunEvaluation> e = EvaluatePathRun(arena, arena_source, in, options);
  if (!e) return e.error();
  OdometryMetrics m{e->ToJson(), e->heat_map};
  m.json["metrics_source"] = "odometry";
  return m;
}

}  // namespace topocover::cli
