#include "run_json.h"

#include "topocover/core/text_file.h"
#include "topocover/evaluation/floor_timeline.h"
#include "topocover/evaluation/path_turns.h"

#include "report_html.h"

#include <filesystem>
#include <numbers>

namespace topocover::cli {
namespace {

nlohmann::json OptionalNumber(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// The world's cell classes, row by row from the south, west to east (o obstacle,
// f free, s standable, r reachable from the start).
std::vector<char> WorldCellClasses(const GridWorld& world) {
  const Grid<std::uint8_t> reachable = world.ReachableFrom(world.start().cell);
  std::vector<char> classes;
  classes.reserve(static_cast<std::size_t>(world.width()) * world.height());
  for (int j = 0; j < world.height(); ++j) {
    for (int i = 0; i < world.width(); ++i) {
      const CellIndex c{i, j};
      classes.push_back(world.IsObstacle(c)    ? 'o'
                        : reachable[c]         ? 'r'
                        : world.IsStandable(c) ? 's'
                                               : 'f');
    }
  }
  return classes;
}

}  // namespace

nlohmann::json SummaryJson(const RunInfo& info, const GridWorld& world,
                           const SimulationResult& result,
                           const TopologicalCoverage* controller) {
  const CoverageStats& s = result.stats;
  nlohmann::json j;
  j["env"] = info.env;
  j["planner"] = info.planner;
  j["seed"] = info.seed;
  j["grid"] = {{"width", world.width()}, {"height", world.height()}};
  j["sensor_range"] = info.sensor_range;
  j["start"] = {{"x", world.start().cell.i},
                {"y", world.start().cell.j},
                {"heading", std::string(ToString(world.start().heading))}};
  j["cells_reachable"] = s.cells_reachable;
  j["covered"] = s.covered;
  j["visits"] = {
      {"never", s.never}, {"once", s.once}, {"twice", s.twice}, {"more", s.more}};
  j["C"] = s.metrics.coverage;
  j["path_length"] = s.metrics.path_length;
  j["minimal_path_length"] = s.metrics.minimal_path_length;
  j["L0"] = OptionalNumber(s.metrics.l0);
  j["L"] = OptionalNumber(s.metrics.l);
  j["steps"] = s.steps;
  j["turns"] = s.turns;
  j["bumps"] = s.bumps;
  j["max_steps"] = result.max_steps;
  // Over the course of the run (docs/metrics.md): t in motion commands.
  j.update(CoverageJson(result.coverage, ""));
  j["rotation_rad"] = s.turns * std::numbers::pi / 2;
  // Strips: straight runs of at least 3 cells (evaluation/path_turns.h).
  std::vector<std::optional<Point2d>> cells;
  cells.reserve(result.path.size());
  for (const CellIndex& c : result.path) cells.push_back(Point2d{1.0 * c.i, 1.0 * c.j});
  j["strips"] = CountTurns(cells, {1e-6, 0.0, 30.0, 3.0}).strips;
  j["finished"] = result.finished;
  j["failed"] = result.failed;
  j["failure"] = result.failure;
  if (controller) j["path_by_part"] = PathPartsJson(controller->summary().path);
  return j;
}

std::string RunLengthCells(const std::vector<char>& classes) {
  std::string out;
  for (std::size_t k = 0; k < classes.size();) {
    std::size_t e = k;
    while (e < classes.size() && classes[e] == classes[k]) ++e;
    out.append(1, classes[k]).append(std::to_string(e - k));
    k = e;
  }
  return out;
}

std::vector<RunMapEvent> MapEvents(const TopologicalCoverage& controller) {
  std::vector<RunMapEvent> events;
  for (const MapEvent& e : controller.map_events()) {
    RunMapEvent ev{e.step, std::string(ToString(e.op)), e.tag, std::nullopt, {}};
    if (e.op == MapEvent::Op::kAddEdge || e.op == MapEvent::Op::kRemoveEdge) {
      ev.other = e.other_tag;
      ev.kind = std::string(ToString(e.edge_kind));
    } else {
      ev.kind = std::string(ToString(e.node_kind));
    }
    events.push_back(std::move(ev));
  }
  return events;
}

void MapInWorld(const TopologicalCoverage& controller, const GridWorld& world,
                std::vector<MapImageNode>* nodes, std::vector<MapImageEdge>* edges) {
  const TopologicalMap& map = controller.map();
  const CellIndex s = world.start().cell;
  const CellIndex f = HeadingStep(world.start().heading);
  const CellIndex l = HeadingStep(TurnedLeft(world.start().heading));
  for (NodeId id : map.Nodes()) {
    const NodeData& n = map.node(id);
    const Point2d p{s.i + n.position.x * f.i + n.position.y * l.i,
                    s.j + n.position.x * f.j + n.position.y * l.j};
    nodes->push_back({n.tag, std::string(ToString(n.kind)), p});
  }
  for (const MapEdgeView& e : map.Edges()) {
    edges->push_back({map.node(e.source).tag, map.node(e.target).tag,
                      std::string(ToString(e.data->kind))});
  }
}

RunRecord SimRunRecord(const RunInfo& info, const GridWorld& world,
                       const SimulationResult& result,
                       const TopologicalCoverage* controller) {
  RunRecord run;
  run.summary = SummaryJson(info, world, result, controller);
  run.env = info.env;
  run.planner = info.planner;
  run.sensor_range = info.sensor_range;
  run.path = result.path;
  for (const TraceStep& t : result.trace) {
    run.trace.push_back({t.step, t.cell.i, t.cell.j, std::string(ToString(t.heading)),
                         result.names[t.state], result.names[t.behaviour]});
  }
  run.world = {world.width(), world.height(), RunLengthCells(WorldCellClasses(world))};
  if (!controller) return run;
  std::vector<MapImageNode> nodes;
  std::vector<MapImageEdge> edges;
  MapInWorld(*controller, world, &nodes, &edges);
  const TopologicalMap& map = controller->map();
  RunMap& m = run.map.emplace();
  std::size_t k = 0;
  for (NodeId id : map.Nodes()) {
    const NodeData& n = map.node(id);
    m.nodes.push_back({static_cast<long long>(id), n.tag, nodes[k].kind,
                       nodes[k].position.x, nodes[k].position.y, n.position.x,
                       n.position.y});
    ++k;
  }
  for (const MapEdgeView& e : map.Edges()) {
    m.edges.push_back({static_cast<long long>(e.source), static_cast<long long>(e.target),
                       std::string(ToString(e.data->kind)), e.data->length,
                       std::string(ToString(e.data->behaviour))});
  }
  run.log.emplace();
  for (const ControllerLogEntry& e : controller->log()) {
    run.log->push_back({e.step, std::string(ToString(e.state)),
                        std::string(ToString(e.behaviour)), e.note});
  }
  // Node tags are those of the map; edges removed later appear only here.
  run.map_events = MapEvents(*controller);
  const TopologicalCoverageSummary& sum = controller->summary();
  run.summary["controller"] = {{"cells", sum.cells},
                               {"splits", sum.splits},
                               {"merges", sum.merges},
                               {"travels", sum.travels},
                               {"frontier_recoveries", sum.frontier_recoveries},
                               {"probes", sum.probes}};
  return run;
}

RunRecord BeliefRunRecord(const TopologicalCoverage& controller,
                          const std::vector<TraceEntry>& trace, const std::string& port) {
  const FreeSpaceBelief& b = *controller.belief();
  // The part of the belief grid that is known or was driven on, with a margin.
  int lo_u = 0, hi_u = 0, lo_v = 0, hi_v = 0;
  bool any = false;
  auto include = [&](CellIndex c) {
    lo_u = any ? std::min(lo_u, c.i) : c.i;
    hi_u = any ? std::max(hi_u, c.i) : c.i;
    lo_v = any ? std::min(lo_v, c.j) : c.j;
    hi_v = any ? std::max(hi_v, c.j) : c.j;
    any = true;
  };
  for (int j = 0; j < b.height(); ++j) {
    for (int i = 0; i < b.width(); ++i) {
      const CellIndex c{i - b.origin().i, j - b.origin().j};
      if (b.State(c) != CellState::kUnknown) include(c);
    }
  }
  for (const TraceEntry& t : trace) include(t.cell);
  const CellIndex o{1 - lo_u, 1 - lo_v};  // world cell = map cell + o
  const int w = hi_u - lo_u + 3, h = hi_v - lo_v + 3;
  std::vector<char> cls(static_cast<std::size_t>(w) * h, 'u');
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const CellIndex c{i - o.i, j - o.j};
      const CellState st = b.State(c);
      cls[static_cast<std::size_t>(j) * w + i] = st == CellState::kObstacle ? 'o'
                                                 : st == CellState::kFree
                                                     ? (b.IsSafe(c) ? 's' : 'f')
                                                     : 'u';
    }
  }
  if (!trace.empty()) {
    b.VisitSafeCellsFrom(trace.front().cell, [&](CellIndex c) {
      cls[static_cast<std::size_t>(c.j + o.j) * w + (c.i + o.i)] = 'r';
      return true;
    });
  }
  static constexpr const char* kHeading[4] = {"E", "N", "W", "S"};
  RunRecord run;
  run.env = "khepera on " + port + " (the robot's belief, map cells)";
  run.planner = "topological";
  run.world = {w, h, RunLengthCells(cls)};
  for (const TraceEntry& t : trace) {
    run.trace.push_back({t.step, t.cell.i + o.i, t.cell.j + o.j,
                         kHeading[((t.dir % 4) + 4) % 4], t.state, t.behaviour});
  }
  const TopologicalMap& map = controller.map();
  RunMap& m = run.map.emplace();
  for (NodeId id : map.Nodes()) {
    const NodeData& n = map.node(id);
    m.nodes.push_back({static_cast<long long>(id), n.tag, std::string(ToString(n.kind)),
                       n.position.x + o.i, n.position.y + o.j, std::nullopt,
                       std::nullopt});
  }
  for (const MapEdgeView& e : map.Edges()) {
    m.edges.push_back({static_cast<long long>(e.source), static_cast<long long>(e.target),
                       std::string(ToString(e.data->kind)), std::nullopt, std::nullopt});
  }
  run.map_events = MapEvents(controller);
  return run;
}

Status WriteRunFolder(const std::string& dir, const RunRecord& run,
                      const std::vector<report::ImageFigure>& figures) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create the output folder: " + ec.message(), dir};
  const std::filesystem::path folder(dir);
  if (Status s = WriteRunRecord(run, (folder / "run.json").string()); !s) return s;
  Result<std::string> page = BuildRunReport(run, figures);
  if (!page) return page.error();
  return WriteTextFile((folder / "report.html").string(), *page);
}

TraceEntry TraceEntryAt(const TopologicalCoverage& controller, const Pose2d& p, double dx,
                        long long step) {
  const long q = std::lround(p.theta / (std::numbers::pi / 2));
  return {
      step,
      {static_cast<int>(std::lround(p.x / dx)), static_cast<int>(std::lround(p.y / dx))},
      static_cast<int>(((q % 4) + 4) % 4),
      std::string(controller.State()),
      std::string(controller.Behaviour())};
}

nlohmann::json PathPartsJson(const PathBreakdown& path) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < kPathPartCount; ++k) {
    j[std::string(ToString(static_cast<PathPart>(k)))] = path.length[k];
  }
  j["total"] = path.Total();
  return j;
}

std::string RunEndReason(const RunLoopResult& end, long long max_steps) {
  switch (end.end) {
    case RunEnd::kFinished:
      return "coverage complete";
    case RunEnd::kFailed:
      return "controller failed: " + end.reason;
    case RunEnd::kBudget:
    case RunEnd::kCallLimit:
      return "the step budget of " + std::to_string(max_steps) + " ended the run";
    case RunEnd::kStopped:
      break;
  }
  return end.reason;
}

}  // namespace topocover::cli
