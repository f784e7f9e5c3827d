// The exact floor geometry's cost on a real trial's path: the footprint's sweep and
// C against the coverable floor, for the regression trial box_cylinder (its truth
// taken every 100 ms, as a 10 frames/s video gives it, with 0.2 mm of tracking noise).
// Also the decode-only rate of a video named by TOPOCOVER_BENCH_VIDEO (the baseline of
// bench/evaluate_throughput.sh). Run:
//   build/bench/bench_evaluation
#include "topocover/environment/environment_format.h"
#include "topocover/evaluation/appearance_composite.h"
#include "topocover/evaluation/arena_floor.h"
#include "topocover/evaluation/floor_timeline.h"
#include "topocover/evaluation/path_turns.h"
#include "topocover/evaluation/real_metrics.h"
#include "topocover/evaluation/swept_region.h"
#include "topocover/vision/renderer.h"
#include "topocover/vision/video_reader.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <random>

namespace topocover {
namespace {

const std::string kDatasets = TOPOCOVER_DATASETS_DIR;

const std::vector<std::optional<Point2d>>& TrialPath() {
  static const std::vector<std::optional<Point2d>> path = [] {
    std::vector<std::optional<Point2d>> p;
    Result<std::vector<TruthPose>> t =
        LoadTruthCsv(kDatasets + "/trials/box_cylinder/truth.csv");
    if (!t) return p;
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0.0, 0.2);
    for (std::size_t k = 0; k < t->size(); k += 10)
      p.push_back(Point2d{(*t)[k].x_mm + noise(rng), (*t)[k].y_mm + noise(rng)});
    return p;
  }();
  return path;
}

const ArenaFloor& Floor() {
  static const ArenaFloor floor = [] {
    Result<Environment> env =
        LoadEnvironmentFile(kDatasets + "/arenas/khepera_box_cylinder.env");
    Result<Arena> arena = ArenaFromEnvironment(*env);
    Result<ArenaFloor> f = BuildArenaFloor(*arena, 55.0);
    RestrictToReachable(&*f, *TrialPath().front());
    return *f;
  }();
  return floor;
}

void BM_SweptRegion(benchmark::State& state) {
  const double tol = state.range(0) / 1000.0;
  Footprint disc;
  double c = 0;
  for (auto _ : state) {
    const FloorRegion swept = SweptRegion(TrialPath(), disc, tol);
    c = ComputeRealRunMetrics(Floor(), swept, 1.0, 55.0).metrics.coverage;
  }
  state.counters["positions"] = static_cast<double>(TrialPath().size());
  state.counters["C"] = c;
}
// The arc tolerance in micrometres.
BENCHMARK(BM_SweptRegion)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// What an interval's resample costs on a raster instead (evaluation/intervals.h): the
// same path's sweep drawn into a mask at 0.25, 0.5 and 1 mm a pixel (the argument in
// micrometres) and counted over the coverable floor, drawn once beforehand.
void BM_SweptMaskCoverage(benchmark::State& state) {
  const double mm_per_px = state.range(0) / 1000.0;
  Footprint disc;
  const Result<RectifyOptions> raster = ArenaRasterOptions(Floor(), mm_per_px);
  const cv::Mat coverable = RasteriseRegion(Floor().coverable, *raster);
  const double pixels = cv::countNonZero(coverable);
  double c = 0;
  for (auto _ : state) {
    cv::Mat swept = SweptMask(TrialPath(), disc, *raster);
    cv::bitwise_and(swept, coverable, swept);
    c = cv::countNonZero(swept) / pixels;
  }
  state.counters["positions"] = static_cast<double>(TrialPath().size());
  state.counters["C_raster"] = c;
}
BENCHMARK(BM_SweptMaskCoverage)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);

// Coverage over the course of the trial on the composites' raster (2 mm a pixel):
// the same path, a time a position.
void BM_FloorCoverage(benchmark::State& state) {
  const Result<ArenaRaster> raster = DrawArena(Floor(), 2.0);
  std::vector<double> t(TrialPath().size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = 0.1 * static_cast<double>(k);
  double c = 0;
  for (auto _ : state)
    c = FloorCoverage(TrialPath(), t, 55.0, *raster)->curve.back().second;
  state.counters["positions"] = static_cast<double>(TrialPath().size());
  state.counters["C_raster"] = c;
}
BENCHMARK(BM_FloorCoverage)->Unit(benchmark::kMillisecond);

// The path's turns and rotation (Douglas-Peucker, then the vertices' angles).
void BM_CountTurns(benchmark::State& state) {
  PathTurns turns;
  for (auto _ : state) turns = CountTurns(TrialPath());
  state.counters["positions"] = static_cast<double>(TrialPath().size());
  state.counters["turns"] = static_cast<double>(turns.turns);
}
BENCHMARK(BM_CountTurns)->Unit(benchmark::kMillisecond);

void BM_ArenaFloor(benchmark::State& state) {
  Result<Environment> env =
      LoadEnvironmentFile(kDatasets + "/arenas/khepera_box_cylinder.env");
  Result<Arena> arena = ArenaFromEnvironment(*env);
  for (auto _ : state) {
    Result<ArenaFloor> f = BuildArenaFloor(*arena, 55.0);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_ArenaFloor)->Unit(benchmark::kMillisecond);

// Frames decoded per second as the tracker reads them (luma through libavcodec).
void BM_DecodeFile(benchmark::State& state) {
  const char* video = std::getenv("TOPOCOVER_BENCH_VIDEO");
  if (!video) {
    state.SkipWithError("TOPOCOVER_BENCH_VIDEO names no video");
    return;
  }
  long long n = 0;
  for (auto _ : state) {
    Result<VideoReader> reader = VideoReader::Open(video);
    if (!reader) {
      state.SkipWithError("cannot open TOPOCOVER_BENCH_VIDEO");
      return;
    }
    cv::Mat frame;
    while (reader->Read(&frame)) ++n;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodeFile)->Unit(benchmark::kMillisecond)->UseRealTime();

// The appearance composite's cost per frame: one 640 x 480 frame with 4:2:0 chroma
// (as MJPEG video decodes), the robot a disc of 12 px radius (a Khepera's top through
// the overhead-arena camera) moving by 4 pixels a frame, gated by the track. Beside
// BM_DecodeFile's time per frame. Argument: 1 in colour, 0 by grey alone.
void BM_AppearanceAddTracked(benchmark::State& state) {
  const cv::Mat background(480, 640, CV_8U, cv::Scalar(120)),
      chroma_background(240, 320, CV_8U, cv::Scalar(128));
  std::vector<TrackFrame> frames;
  for (int k = 0; k < 64; ++k) {
    TrackFrame f;
    f.grey = background.clone();
    cv::circle(f.grey, cv::Point(200 + 4 * k, 240), 12, cv::Scalar(60), cv::FILLED,
               cv::LINE_AA);
    f.background = background;
    f.cb = chroma_background.clone();
    f.cr = chroma_background.clone();
    cv::circle(f.cr, cv::Point(100 + 2 * k, 120), 6, cv::Scalar(150), cv::FILLED);
    f.background_cb = f.background_cr = chroma_background;
    frames.push_back(f);
  }
  AppearanceOptions o;
  if (state.range(0) == 0) o.chroma_threshold = 0;
  AppearanceAccumulator acc(o);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % frames.size();
    benchmark::DoNotOptimize(acc.AddTracked(frames[i], {200.0 + 4.0 * i, 240.0}, 12.0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AppearanceAddTracked)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace topocover

BENCHMARK_MAIN();
