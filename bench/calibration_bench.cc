// The 13-view intrinsic calibration (opencv-doc's left*.jpg) by Ceres against
// cv::calibrateCamera on the same corners, in one run. Run:
//   build/bench/bench_calibration
#include "topocover/calibration/intrinsics.h"

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>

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

}  // namespace
}  // namespace topocover

BENCHMARK_MAIN();
