// Coverage over the course of a run, one definition for every kind of run (the grid
// simulator's cells; a floor's pixels): the floor is a set of coverable cells, and
// each move of the robot sweeps some of them. From the moves in order:
//   - C(t), the coverable area covered by time t (steps on the grid, seconds on the
//     floor), and the times C first reaches 50, 90, 95 and 99% of the coverable area
//     and of the run's final coverage;
//   - the productive path (what moves cover new floor) and the transit path (over
//     floor covered before): a move counts as productive by the share of the cells
//     it sweeps that were new, so the two add up to the path length;
//   - repeated coverage: the cells swept once, twice, three times or more, and the
//     overlap ratio (cells swept more than once over cells swept).
// docs/metrics.md, "Over the course of a run".
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace topocover {

// The coverage percentages the times are reported for.
inline constexpr std::array<int, 4> kCoverageMilestones = {50, 90, 95, 99};

struct RunCoverage {
  // [t, C] at the start and after every move that covered new floor; C in [0, 1] of
  // the coverable area.
  std::vector<std::pair<double, double>> curve;
  // Per kCoverageMilestones: the first t where C reaches that percentage of the
  // coverable area (nullopt: never), and of the final C.
  std::array<std::optional<double>, 4> time_to_coverable, time_to_final;
  double path_length = 0.0, productive_path = 0.0, transit_path = 0.0;
  long long once = 0, twice = 0, more = 0;  // cells swept once, twice, three times +
  double overlap_ratio = 0.0;               // (twice + more) / (once + twice + more)
};

// `r` with its curve scaled so that it ends at `final_c` (the run's C measured exactly,
// where the timeline's cells only approximate the floor), and the times to the
// coverable area's milestones taken anew on it.
RunCoverage ScaledTo(RunCoverage r, double final_c);

// At most `max_points` (at least 2) of the curve's points, evenly spaced over them,
// the first and the last kept: for a report.
std::vector<std::pair<double, double>> DecimatedCurve(
    const std::vector<std::pair<double, double>>& curve, std::size_t max_points = 1000);

class CoverageTimeline {
 public:
  // `cells`: the cells of the floor raster, indexed 0 .. cells - 1; `coverable`: how
  // many of them C counts (its denominator). `start_t`: the run's start; `start_cells`
  // are covered then (the robot's footprint at its start).
  CoverageTimeline(std::size_t cells, long long coverable, double start_t,
                   std::span<const std::size_t> start_cells);

  // A move ending at `t` of `length` (in the path's unit), sweeping `swept` (each
  // cell once; cells off the coverable floor left out). A move that sweeps no cell
  // (a turn; a move shorter than a cell) passes its length on to the next move that
  // sweeps some, or to the transit path at the end.
  void AddMove(double t, double length, std::span<const std::size_t> swept);

  RunCoverage Summary() const;
  // How often each cell was swept (the start counts once): a heat map.
  const std::vector<std::uint32_t>& counts() const { return counts_; }

 private:
  std::vector<std::uint32_t> counts_;
  long long coverable_, covered_ = 0;
  double pending_ = 0.0;  // length of moves that swept no cell yet
  RunCoverage run_;
};

}  // namespace topocover
