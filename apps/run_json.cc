#include "run_json.h"

namespace topocover::cli {
namespace {

nlohmann::json OptionalNumber(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json SummaryJson(const RunInfo& info, const GridWorld& world,
                           const SimulationResult& result) {
  const CoverageStats& s = result.stats;
  nlohmann::json j;
  j["env"] = info.env;
  j["planner"] = info.planner;
  j["seed"] = info.seed;
  j["grid"] = {{"width", world.width()}, {"height", world.height()}};
  j["sensor_range"] = info.sensor_range;
  j["start"] = {{"x", world.start().cell.i}, {"y", world.start().cell.j},
                {"heading", std::string(ToString(world.start().heading))}};
  j["cells_reachable"] = s.cells_reachable;
  j["covered"] = s.covered;
  j["visits"] = {{"never", s.never}, {"once", s.once}, {"twice", s.twice}, {"more", s.more}};
  j["C"] = s.metrics.coverage;
  j["path_length"] = s.metrics.path_length;
  j["minimal_path_length"] = s.metrics.minimal_path_length;
  j["L0"] = OptionalNumber(s.metrics.l0);
  j["L"] = OptionalNumber(s.metrics.l);
  j["steps"] = s.steps;
  j["turns"] = s.turns;
  j["bumps"] = s.bumps;
  j["max_steps"] = result.max_steps;
  j["finished"] = result.finished;
  j["failed"] = result.failed;
  j["failure"] = result.failure;
  return j;
}

nlohmann::json RunJson(const RunInfo& info, const GridWorld& world,
                       const SimulationResult& result) {
  nlohmann::json j = SummaryJson(info, world, result);
  nlohmann::json path = nlohmann::json::array();
  for (const CellIndex& c : result.path) path.push_back({c.i, c.j});
  j["path"] = std::move(path);
  nlohmann::json trace = nlohmann::json::array();
  for (const TraceStep& t : result.trace) {
    trace.push_back({{"step", t.step},
                     {"x", t.cell.i},
                     {"y", t.cell.j},
                     {"heading", std::string(ToString(t.heading))},
                     {"state", result.names[t.state]},
                     {"behaviour", result.names[t.behaviour]}});
  }
  j["trace"] = std::move(trace);
  return j;
}

}  // namespace topocover::cli
