// run.json: one run of a coverage planner as the browser viewer, the report and the
// tests read it, whichever robot ran it (docs/run-json.md). One type, written by
// `topocover sim --out` and `topocover khepera --out`, read by `topocover view`.
#pragma once

#include "topocover/core/error.h"
#include "topocover/core/geometry.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace topocover::cli {

// The world the run is drawn on: a class letter per cell, run-length coded row by
// row from the south, west to east ("o52r48..."; docs/run-json.md).
struct RunWorld {
  int width = 0;
  int height = 0;
  std::string cells;
};

// One planner step: the cell the robot stands on (world cells), its heading
// ("N", "E", "S" or "W") and the planner's state and behaviour after the step.
struct RunTraceStep {
  long long step = 0;  // motion commands so far
  int x = 0;
  int y = 0;
  std::string heading;
  std::string state;
  std::string behaviour;
};

struct RunMapNode {
  long long id = 0;
  int tag = 0;
  std::string kind;
  double x = 0;  // world cells
  double y = 0;
  std::optional<double> u, v;  // the controller's map frame, where known
};

struct RunMapEdge {
  long long source = 0;  // node ids
  long long target = 0;
  std::string kind;
  std::optional<double> length;  // strips
  std::optional<std::string> behaviour;
};

struct RunMap {
  std::vector<RunMapNode> nodes;
  std::vector<RunMapEdge> edges;
};

// A change of the map, in order (op: "add node", "set kind", "add edge", "remove
// edge"); `other` is an edge's second end.
struct RunMapEvent {
  long long step = 0;
  std::string op;
  int tag = 0;
  std::optional<int> other;
  std::string kind;
};

struct RunLogEntry {
  long long step = 0;
  std::string state;
  std::string behaviour;
  std::string note;
};

struct RunRecord {
  std::string env;      // the environment's source, or what the robot ran on
  std::string planner;  // planner name
  double sensor_range = 0;
  RunWorld world;
  std::vector<RunTraceStep> trace;  // the start first
  std::vector<CellIndex> path;      // every cell stood on, where the world is known
  std::optional<RunMap> map;        // the topological controller's
  std::vector<RunMapEvent> map_events;
  std::optional<std::vector<RunLogEntry>> log;  // the controller's state changes
  // The run's figures (C, L, coverage over time, ...; docs/run-json.md's table), an
  // object whose keys this type does not own.
  nlohmann::json summary = nlohmann::json::object();
};

// The run.json document: the summary's keys with the record's own beside them.
nlohmann::json ToJson(const RunRecord& run);

// Reads a run.json document; `source` names it in errors, which say which key is
// missing or wrong. The world's size and the trace (non-empty, inside the world) are
// checked.
Result<RunRecord> RunRecordFromJson(const nlohmann::json& doc, const std::string& source);

Result<RunRecord> ReadRunRecord(const std::string& path);
Status WriteRunRecord(const RunRecord& run, const std::string& path);

}  // namespace topocover::cli
