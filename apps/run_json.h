// A run's documents: the summary `topocover sim --json` prints, and the run record
// (run.json, docs/run-json.md) of a simulator run or of a controller's run on a
// robot whose world is only what it knows.
#pragma once

#include "topocover/controller/run_loop.h"
#include "topocover/controller/topological_coverage.h"
#include "topocover/gridworld/grid_world.h"
#include "topocover/gridworld/map_image.h"
#include "topocover/gridworld/simulation.h"
#include "topocover/report/html.h"

#include "run_record.h"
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

// The run's summary (docs/run-json.md); for the topological controller (`controller`
// not null) with its path by part.
nlohmann::json SummaryJson(const RunInfo& info, const GridWorld& world,
                           const SimulationResult& result,
                           const TopologicalCoverage* controller = nullptr);
// The summary with the path, the trace and the world, and for the topological
// controller its map, log, map events and summary ("controller").
RunRecord SimRunRecord(const RunInfo& info, const GridWorld& world,
                       const SimulationResult& result,
                       const TopologicalCoverage* controller);

// run.json's world "cells": a class letter per cell, row by row from the south, west
// to east, run-length coded ("o52f1r48..."; docs/run-json.md).
std::string RunLengthCells(const std::vector<char>& classes);

// The controller's map changes in order (docs/run-json.md).
std::vector<RunMapEvent> MapEvents(const TopologicalCoverage& controller);

// The controller's map in world cells (its map frame is the robot's start frame).
void MapInWorld(const TopologicalCoverage& controller, const GridWorld& world,
                std::vector<MapImageNode>* nodes, std::vector<MapImageEdge>* edges);

// A controller's run on a robot that has no known world (a Khepera): the trace in its
// map cells, and the run record for the browser viewer (docs/viewer.md), the world
// being what the robot knows, its belief grid (map cells dx across, u east, v north
// on the screen).
struct TraceEntry {
  long long step;
  CellIndex cell;  // map cell (u, v) of the start frame
  int dir;
  std::string state, behaviour;
};
RunRecord BeliefRunRecord(const TopologicalCoverage& controller,
                          const std::vector<TraceEntry>& trace, const std::string& port);
// The trace's entry after `step` motion commands: the map cell of the odometry (cells
// `dx` across), its heading to the nearest quarter turn, the controller's state.
TraceEntry TraceEntryAt(const TopologicalCoverage& controller, const Pose2d& odometry,
                        double dx, long long step);
// The controller's path by part (path_parts.h): {"strips": length, ...}, each in
// the robot's length unit, with "total".
nlohmann::json PathPartsJson(const PathBreakdown& path);
// Why a run of the controller ended, in words ("coverage complete", ...).
std::string RunEndReason(const RunLoopResult& end, long long max_steps);

// Writes DIR/run.json and DIR/report.html (the browser viewer, with `figures` below
// the run's metrics) for a run; DIR is created if missing.
Status WriteRunFolder(const std::string& dir, const RunRecord& run,
                      const std::vector<report::ImageFigure>& figures = {});

}  // namespace topocover::cli
