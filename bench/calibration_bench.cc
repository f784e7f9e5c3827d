// The 13-view intrinsic calibration (opencv-doc's left*.jpg) by Ceres against
// cv::calibrateCamera on the same corners, in one run; the floor calibration with
// its leave-one-out fits on N points. Run:
//   build/bench/bench_calibration
#include "topocover/calibration/floor.h"
#include "topocover/calibration/intrinsics.h"

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>

#include <random>

namespace topocover {
namespace {

const std::vector<ChessboardView>& Views() {
  static const std::vector<ChessboardView> views = [] {
    std::vector<ChessboardView> v;
    for (int k = 1; k <= 14; ++k) {
      if (k == 10) continue;
      char name[96];
      std::snprintf(name, sizeof name,
                    "/usr/share/doc/opencv-doc/examples/data/left%02d.jpg", k);
      Result<ChessboardView> view = FindChessboard(name, BoardSpec{});
      if (view) v.push_back(*view);
    }
    return v;
  }();
  return views;
}

void BM_CeresIntrinsics(benchmark::State& state) {
  if (Views().size() != 13) {
    state.SkipWithError("opencv-doc's left*.jpg not found");
    return;
  }
  double rms = 0;
  for (auto _ : state) {
    Result<IntrinsicsSummary> s = CalibrateIntrinsics(Views(), BoardSpec{});
    rms = s ? s->rms_px : -1;
  }
  state.counters["rms_px"] = rms;
}
BENCHMARK(BM_CeresIntrinsics)->Unit(benchmark::kMillisecond);

void BM_OpenCvCalibrateCamera(benchmark::State& state) {
  if (Views().size() != 13) {
    state.SkipWithError("opencv-doc's left*.jpg not found");
    return;
  }
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const ChessboardView& v : Views()) {
    object.emplace_back();
    for (const Point3d& p : BoardPoints(BoardSpec{}))
      object.back().emplace_back(p.x, p.y, p.z);
    image.emplace_back();
    for (const Point2d& p : v.corners) image.back().emplace_back(p.x, p.y);
  }
  double rms = 0;
  for (auto _ : state) {
    cv::Mat k = cv::Mat::eye(3, 3, CV_64F), d;
    std::vector<cv::Mat> r, t;
    rms = cv::calibrateCamera(object, image, cv::Size(640, 480), k, d, r, t);
  }
  state.counters["rms_px"] = rms;
}
BENCHMARK(BM_OpenCvCalibrateCamera)->Unit(benchmark::kMillisecond);

// `topocover calibrate floor` on N points: floor points spread over the overhead
// arena's view, their pixels through its calibration (fitted from its 69 points,
// strong barrel distortion) with 0.3 px of noise; the fit, its covariance and the N
// leave-one-out fits.
void BM_CalibrateFloor(benchmark::State& state) {
  Result<std::vector<FloorCorrespondence>> arena =
      LoadFloorPoints(TOPOCOVER_DATASETS_DIR "/overhead-arena/calibrationPoints.xml");
  if (!arena) {
    state.SkipWithError("datasets/overhead-arena not found");
    return;
  }
  const FloorCalibration truth = CalibrateFloor(*arena, {}, nullptr, false)->calibration;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(-450.0, 450.0);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<FloorCorrespondence> points;
  while (points.size() < static_cast<std::size_t>(state.range(0))) {
    const Point2d floor{at(rng), at(rng)};
    if (std::hypot(floor.x, floor.y) > 450) continue;
    const Point2d px = FloorToImage(truth, floor);
    points.push_back({floor, {px.x + noise(rng), px.y + noise(rng)}});
  }
  for (auto _ : state) {
    Result<FloorSummary> s = CalibrateFloor(points, {});
    if (!s) {
      state.SkipWithError(s.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(s->loo_mean_error_mm);
  }
}
BENCHMARK(BM_CalibrateFloor)
    ->Arg(69)
    ->Arg(300)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace topocover

BENCHMARK_MAIN();
