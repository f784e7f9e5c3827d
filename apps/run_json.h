// JSON documents of a simulation run: the summary `topocover sim --json` prints,
// and run.json, which adds the path and the trace (docs/run-json.md).
#pragma once

#include "topocover/controller/topological_coverage.h"
#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/map_image.h"
#include "topocover/gridworld/simulation.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace topocover::cli {

struct RunInfo {
  std::string env;  // the environment's source ("embedded:default" or a path)
  std::string planner;
  std::uint64_t seed = 0;
  double sensor_range = 0;
};

nlohmann::json SummaryJson(const RunInfo& info, const GridWorld& world,
                           const SimulationResult& result);
// The summary plus "path" ([[i, j], ...]) and "trace", and for the topological
// controller "map" and "log".
nlohmann::json RunJson(const RunInfo& info, const GridWorld& world,
                       const SimulationResult& result,
                       const TopologicalCoverage* controller);

// run.json's world "cells": a class letter per cell, row by row from the south, west
// to east, run-length coded ("o52f1r48..."; docs/run-json.md).
std::string RunLengthCells(const std::vector<char>& classes);

// run.json's "map_events": the controller's map changes in order (docs/run-json.md).
nlohmann::json MapEventsJson(const TopologicalCoverage& controller);

// The controller's map in world cells (its map frame is the robot's start frame).
void MapInWorld(const TopologicalCoverage& controller, const GridWorld& world,
                std::vector<MapImageNode>* nodes, std::vector<MapImageEdge>* edges);

// A controller's run on a robot that has no known world (a Khepera): the trace in its
// map cells, and run.json for the browser viewer (docs/viewer.md), the world being
// what the robot knows, its belief grid (map cells dx across, u east, v north on the
// screen).
struct TraceEntry {
  long long step;
  CellIndex cell;  // map cell (u, v) of the start frame
  int dir;
  std::string state, behaviour;
};
nlohmann::json RunForViewer(const TopologicalCoverage& controller,
                            const std::vector<TraceEntry>& trace,
                            const std::string& port);

}  // namespace topocover::cli
