// 95% intervals of a real run's C and L by resampling every error source the
// pipeline knows, each resample a whole evaluation of the run:
// - the floor calibration: its parameters' offsets drawn from the fit's covariance,
//   each position moved by them through its derivatives (linearised: the floor
//   positions vary as the calibration's data allow);
// - the robot's height, drawn from its uncertainty;
// - each frame's position, moved by Gaussian noise of its fit's standard error (with
//   a floor: a fit's own error understates what an edge's bias can do);
// - the path between frames: the estimate joins frames by chords, which cut a
//   turning robot's corners, and ends each run at a frame, though the robot moved
//   on before and after. The farthest it can have been, going as far as on its
//   neighbouring steps: a point between each two frames as far from the chord's
//   midpoint as such a step bent at its middle gets (towards the side the curve
//   through the neighbours bends to), and each run's ends carried on by a step;
// - bridged gaps: the straight bridge is one guess; the robot, going on at the
//   track's median step, may have gone farther and turned: the farthest path is a
//   run along the heading before the gap, a straight run and a run along the
//   heading after it (a corner, or a U), as long as the robot went.
// The last two are bounds, not draws: every other resample takes the chords and
// straight bridges, the others the farthest paths, so that the interval spans both
// (a robot turning on the spot follows the chords, one turning as it goes bends
// away from them).
// The interval is the resamples' central 95%, widened where needed to hold the
// estimate itself.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/evaluation/arena_floor.h"
#include "topocover/evaluation/footprint.h"
#include "topocover/evaluation/image_path.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct IntervalOptions {
  // Resamples (at least 10); each is a whole evaluation of the run.
  int resamples = 30;
  // The per-frame noise is each frame's standard error, at least this (pixels).
  double min_track_sigma_px = 0.05;
  // The robot's height's uncertainty, mm (1 sigma; 0: known).
  double height_sigma_mm = 0.0;
  // The path between frames and across bridged gaps resampled (as above).
  bool between_frames = true;
  bool gaps = true;
  // Each resample's C is the estimate's plus the change the resample makes to C on a
  // raster of this many mm per pixel (its sweep drawn, SweptMask, over the coverable
  // floor drawn once): the raster's own bias is the same for both and cancels, and a
  // resample costs a few milliseconds (docs/evaluation.md). Coarser where the arena
  // would be more than 16 million pixels. 0: each resample's exact sweep (SweptRegion,
  // about 0.1 s each).
  double raster_mm_per_px = 0.25;
  // The exact sweeps' arc tolerance, mm (the spread needs no finer arcs).
  double arc_tolerance_mm = 0.01;
  std::uint64_t seed = 1;
  // Worker threads (0: the machine's cores, at most 4).
  int threads = 0;

  bool IsValid(std::string* error) const;
};

struct MetricInterval {
  double lo = 0.0, hi = 0.0;
};

struct MetricIntervals {
  MetricInterval c;
  std::optional<MetricInterval> l;  // none where L is not defined
  int resamples = 0;
};

// What one run's evaluation needs: its tracked path in pixels, the calibration and
// the robot's height, the arena (the coverable floor settled), the footprint, the
// strip width and the longest gap bridged (frames); and the estimate's C and L.
struct RunForIntervals {
  std::vector<ImagePathPoint> path;
  FloorCalibration floor;
  double height_mm = 0.0;
  Footprint footprint;
  double dx_mm = 55.0;
  std::size_t max_gap_frames = 45;
  double c = 0.0;
  std::optional<double> l;
};

MetricIntervals ResampleIntervals(const ArenaFloor& arena, const RunForIntervals& run,
                                  const IntervalOptions& options);

}  // namespace topocover
