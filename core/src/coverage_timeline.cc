#include "topocover/core/coverage_timeline.h"

#include <algorithm>

namespace topocover {

CoverageTimeline::CoverageTimeline(std::size_t cells, long long coverable, double start_t,
                                   std::span<const std::size_t> start_cells)
    : counts_(cells, 0), coverable_(std::max<long long>(coverable, 1)) {
  for (std::size_t c : start_cells) {
    if (c < counts_.size() && counts_[c]++ == 0) ++covered_;
  }
  run_.curve.emplace_back(start_t, static_cast<double>(covered_) / coverable_);
}

void CoverageTimeline::AddMove(double t, double length,
                               std::span<const std::size_t> swept) {
  long long fresh = 0, counted = 0;
  for (std::size_t c : swept) {
    if (c >= counts_.size()) continue;
    ++counted;
    if (counts_[c]++ == 0) ++fresh;
  }
  run_.path_length += length;
  // A move too short to sweep any cell (less than a pixel on a floor raster) passes
  // its length on to the next one that does.
  if (counted == 0) {
    pending_ += length;
    return;
  }
  const double carried = length + pending_;
  pending_ = 0.0;
  const double productive =
      carried * static_cast<double>(fresh) / static_cast<double>(counted);
  run_.productive_path += productive;
  run_.transit_path += carried - productive;
  if (fresh > 0) {
    covered_ += fresh;
    run_.curve.emplace_back(t, static_cast<double>(covered_) / coverable_);
  }
}

namespace {

// The first t where the curve reaches `fraction` of `of` (nullopt: never).
std::optional<double> TimeTo(const std::vector<std::pair<double, double>>& curve,
                             double fraction, double of) {
  if (!(of > 0)) return std::nullopt;
  for (const auto& [t, c] : curve)
    if (c >= fraction * of - 1e-12) return t;
  return std::nullopt;
}

void Milestones(RunCoverage& r) {
  const double final_c = r.curve.back().second;
  for (std::size_t k = 0; k < kCoverageMilestones.size(); ++k) {
    const double f = kCoverageMilestones[k] / 100.0;
    r.time_to_coverable[k] = TimeTo(r.curve, f, 1.0);
    r.time_to_final[k] = TimeTo(r.curve, f, final_c);
  }
}

}  // namespace

std::vector<std::pair<double, double>> DecimatedCurve(
    const std::vector<std::pair<double, double>>& curve, std::size_t max_points) {
  max_points = std::max<std::size_t>(max_points, 2);
  const std::size_t n = curve.size();
  const std::size_t stride = n > max_points ? (n + max_points - 2) / (max_points - 1) : 1;
  std::vector<std::pair<double, double>> out;
  for (std::size_t k = 0; k < n; k += stride) out.push_back(curve[k]);
  if (n > 0 && (n - 1) % stride != 0) out.push_back(curve.back());
  return out;
}

RunCoverage ScaledTo(RunCoverage r, double final_c) {
  const double last = r.curve.back().second;
  if (last > 0) {
    for (auto& point : r.curve) point.second *= final_c / last;
  }
  Milestones(r);
  return r;
}

RunCoverage CoverageTimeline::Summary() const {
  RunCoverage r = run_;
  r.transit_path += pending_;  // the last moves swept nothing: over covered floor
  Milestones(r);
  for (std::uint32_t n : counts_) {
    if (n == 1) ++r.once;
    if (n == 2) ++r.twice;
    if (n >= 3) ++r.more;
  }
  const long long swept = r.once + r.twice + r.more;
  r.overlap_ratio = swept > 0 ? static_cast<double>(r.twice + r.more) / swept : 0.0;
  return r;
}

}  // namespace topocover
