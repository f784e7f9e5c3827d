// Tracking throughput on a 640 x 480 video, as ratios in one run: decode only, our
// tracker (decode included), OpenCV's HoughCircles on every frame (decode
// included). The video is rendered at start-up through the overhead-arena camera.
// Run: build/bench/bench_vision
#include "topocover/vision/renderer.h"
#include "topocover/vision/track_video.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <numbers>

namespace topocover {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  std::string video;
  FloorCalibration floor;
  long long frames = 0;
};

const Fixture& Video() {
  static const Fixture f = [] {
    Fixture x;
    const fs::path arena = fs::path(TOPOCOVER_DATASETS_DIR) / "overhead-arena";
    Result<std::vector<FloorCorrespondence>> pts =
        LoadFloorPoints((arena / "calibrationPoints.xml").string());
    x.floor = CalibrateFloor(*pts, FloorOptions{}, nullptr, false)->calibration;
    std::vector<TruthPose> truth;
    for (int k = 0; k <= 600; ++k) {
      const double t = k / 30.0;
      truth.push_back({t, 250 * std::cos(t / 3), 250 * std::sin(t / 3),
                       t / 3 + std::numbers::pi / 2});
    }
    x.video = (fs::temp_directory_path() / "topocover_bench_vision.avi").string();
    RenderOptions o;
    x.frames = RenderVideo(truth, x.floor,
                           cv::imread((arena / "background.png").string()), o, x.video)
                   ->frames;
    return x;
  }();
  return f;
}

void BM_DecodeOnly(benchmark::State& state) {
  const Fixture& f = Video();
  long long n = 0;
  for (auto _ : state) {
    cv::VideoCapture cap(f.video, cv::CAP_FFMPEG);
    cv::Mat frame;
    while (cap.read(frame)) ++n;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodeOnly)->Unit(benchmark::kMillisecond);

void Track(benchmark::State& state, Detector detector) {
  const Fixture& f = Video();
  // The background as a file, so the timing is one decoding pass, like decode only.
  const std::string bg = (fs::temp_directory_path() / "topocover_bench_bg.png").string();
  {
    cv::VideoCapture cap(f.video, cv::CAP_FFMPEG);
    std::vector<cv::Mat> samples;
    cv::Mat frame, grey;
    for (long long k = 0; cap.read(frame); ++k) {
      if (k % 20 == 0) {
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
        samples.push_back(grey.clone());
      }
    }
    cv::imwrite(bg, MedianBackground(samples));
  }
  TrackVideoOptions o;
  o.detector = detector;
  o.background_path = bg;
  long long n = 0, tracked = 0;
  for (auto _ : state) {
    Result<TrackVideoResult> r = TrackVideo(f.video, &f.floor, o);
    n += r->frames;
    tracked = r->tracked;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
  state.counters["tracked"] = static_cast<double>(tracked);
}
void BM_TrackTopocover(benchmark::State& state) { Track(state, Detector::kTopocover); }
void BM_TrackOpenCvHoughCircles(benchmark::State& state) {
  Track(state, Detector::kOpenCv);
}
BENCHMARK(BM_TrackTopocover)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackOpenCvHoughCircles)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace topocover

BENCHMARK_MAIN();
