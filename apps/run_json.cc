#include "run_json.h"

#include "topocover/evaluation/floor_timeline.h"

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
                           const SimulationResult& result) {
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
  j["finished"] = result.finished;
  j["failed"] = result.failed;
  j["failure"] = result.failure;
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

nlohmann::json MapEventsJson(const TopologicalCoverage& controller) {
  nlohmann::json events = nlohmann::json::array();
  for (const MapEvent& e : controller.map_events()) {
    nlohmann::json ev = {
        {"step", e.step}, {"op", std::string(ToString(e.op))}, {"tag", e.tag}};
    if (e.op == MapEvent::Op::kAddEdge || e.op == MapEvent::Op::kRemoveEdge) {
      ev["other"] = e.other_tag;
      ev["kind"] = std::string(ToString(e.edge_kind));
    } else {
      ev["kind"] = std::string(ToString(e.node_kind));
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

nlohmann::json RunJson(const RunInfo& info, const GridWorld& world,
                       const SimulationResult& result,
                       const TopologicalCoverage* controller) {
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
  j["world"] = {{"width", world.width()},
                {"height", world.height()},
                {"cells", RunLengthCells(WorldCellClasses(world))}};
  if (controller) {
    std::vector<MapImageNode> nodes;
    std::vector<MapImageEdge> edges;
    MapInWorld(*controller, world, &nodes, &edges);
    const TopologicalMap& map = controller->map();
    nlohmann::json jn = nlohmann::json::array();
    std::size_t k = 0;
    for (NodeId id : map.Nodes()) {
      const NodeData& n = map.node(id);
      jn.push_back({{"id", id},
                    {"tag", n.tag},
                    {"kind", nodes[k].kind},
                    {"x", nodes[k].position.x},
                    {"y", nodes[k].position.y},
                    {"u", n.position.x},
                    {"v", n.position.y}});
      ++k;
    }
    nlohmann::json je = nlohmann::json::array();
    for (const MapEdgeView& e : map.Edges()) {
      je.push_back({{"source", e.source},
                    {"target", e.target},
                    {"kind", std::string(ToString(e.data->kind))},
                    {"length", e.data->length},
                    {"behaviour", std::string(ToString(e.data->behaviour))}});
    }
    j["map"] = {{"nodes", std::move(jn)}, {"edges", std::move(je)}};
    nlohmann::json log = nlohmann::json::array();
    for (const ControllerLogEntry& e : controller->log()) {
      log.push_back({{"step", e.step},
                     {"state", std::string(ToString(e.state))},
                     {"behaviour", std::string(ToString(e.behaviour))},
                     {"note", e.note}});
    }
    j["log"] = std::move(log);
    // Node tags are those of "map"; edges removed later appear only here.
    j["map_events"] = MapEventsJson(*controller);
    const TopologicalCoverageSummary& sum = controller->summary();
    j["controller"] = {{"cells", sum.cells},
                       {"splits", sum.splits},
                       {"merges", sum.merges},
                       {"travels", sum.travels},
                       {"frontier_recoveries", sum.frontier_recoveries},
                       {"probes", sum.probes}};
  }
  return j;
}

nlohmann::json RunForViewer(const TopologicalCoverage& controller,
                            const std::vector<TraceEntry>& trace,
                            const std::string& port) {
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
  nlohmann::json jt = nlohmann::json::array();
  for (const TraceEntry& t : trace) {
    jt.push_back({{"step", t.step},
                  {"x", t.cell.i + o.i},
                  {"y", t.cell.j + o.j},
                  {"heading", kHeading[((t.dir % 4) + 4) % 4]},
                  {"state", t.state},
                  {"behaviour", t.behaviour}});
  }
  const TopologicalMap& map = controller.map();
  nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
  for (NodeId id : map.Nodes()) {
    const NodeData& n = map.node(id);
    nodes.push_back({{"id", id},
                     {"tag", n.tag},
                     {"kind", std::string(ToString(n.kind))},
                     {"x", n.position.x + o.i},
                     {"y", n.position.y + o.j}});
  }
  for (const MapEdgeView& e : map.Edges()) {
    edges.push_back({{"source", e.source},
                     {"target", e.target},
                     {"kind", std::string(ToString(e.data->kind))}});
  }
  return {{"env", "khepera on " + port + " (the robot's belief, map cells)"},
          {"planner", "topological"},
          {"sensor_range", 0},
          {"world", {{"width", w}, {"height", h}, {"cells", RunLengthCells(cls)}}},
          {"trace", std::move(jt)},
          {"map", {{"nodes", std::move(nodes)}, {"edges", std::move(edges)}}},
          {"map_events", MapEventsJson(controller)}};
}

}  // namespace topocover::cli
