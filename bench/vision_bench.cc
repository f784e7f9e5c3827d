// Tracking throughput on a 640 x 480 video, as ratios in one run: decode only, our
// tracker (decode included), OpenCV's HoughCircles on every frame (decode
// included), for the same footage in several codecs; and the two detectors alone
// on frames already in memory. The video is rendered at start-up through the
// overhead-arena camera (MJPG, a minute at 15 frames/s) and re-encoded into the
// other codecs.
// Run: build/bench/bench_vision
#include "topocover/vision/renderer.h"
#include "topocover/vision/track_video.h"
#include "topocover/vision/video_reader.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <numbers>

namespace topocover {
namespace {

namespace fs = std::filesystem;

struct Codec {
  const char* name;       // as the benchmark's label
  const char* extension;  // the container
  int fourcc;
};
// MJPG: what `topocover render` writes; MPEG-4 part 2 (FMP4, as DivX / Xvid
// cameras write) and H.264 (most cameras now); uncompressed I420 (lab capture
// cards).
const Codec kCodecs[] = {
    {"MJPG", "avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')},
    {"MPEG-4", "avi", cv::VideoWriter::fourcc('F', 'M', 'P', '4')},
    {"H.264", "mkv", cv::VideoWriter::fourcc('H', '2', '6', '4')},
    {"raw I420", "avi", cv::VideoWriter::fourcc('I', '4', '2', '0')},
};
constexpr int kCodecCount = static_cast<int>(std::size(kCodecs));

struct Fixture {
  std::vector<std::string> videos;  // per codec; empty when it cannot be written
  std::string background;           // the median background as a file
  FloorCalibration floor;
  double radius_px = 0;
  std::vector<cv::Mat> frames;  // the first frames, decoded, grey, for detector-only runs
};

const Fixture& Video() {
  static const Fixture f = [] {
    Fixture x;
    const fs::path arena = fs::path(TOPOCOVER_DATASETS_DIR) / "overhead-arena";
    Result<std::vector<FloorCorrespondence>> pts =
        LoadFloorPoints((arena / "calibrationPoints.xml").string());
    x.floor = CalibrateFloor(*pts, FloorOptions{}, nullptr, false)->calibration;
    x.radius_px = ImageRadius(x.floor, {0, 0}, 55.0);
    std::vector<TruthPose> truth;
    // A minute of motion (900 frames at the renderer's 15 frames/s): three loops
    // of a 250 mm circle.
    for (int k = 0; k <= 1800; ++k) {
      const double t = k / 30.0;
      truth.push_back({t, 250 * std::cos(t / 3), 250 * std::sin(t / 3),
                       t / 3 + std::numbers::pi / 2});
    }
    const fs::path tmp = fs::temp_directory_path();
    x.videos.assign(kCodecCount, "");
    x.videos[0] = (tmp / "topocover_bench_vision.avi").string();
    if (!RenderVideo(truth, x.floor, cv::imread((arena / "background.png").string()),
                     RenderOptions{}, x.videos[0])) {
      std::abort();
    }
    std::vector<cv::Mat> samples;
    std::vector<cv::VideoWriter> writers(kCodecCount);
    cv::VideoCapture cap(x.videos[0], cv::CAP_FFMPEG);
    const double fps = cap.get(cv::CAP_PROP_FPS);
    cv::Mat frame, grey;
    for (long long k = 0; cap.read(frame); ++k) {
      if (k == 0) {
        for (int c = 1; c < kCodecCount; ++c) {
          const std::string path =
              (tmp / (std::string("topocover_bench_vision_") + std::to_string(c) + "." +
                      kCodecs[c].extension))
                  .string();
          if (writers[c].open(path, cv::CAP_FFMPEG, kCodecs[c].fourcc, fps, frame.size()))
            x.videos[c] = path;
        }
      }
      for (int c = 1; c < kCodecCount; ++c)
        if (writers[c].isOpened()) writers[c].write(frame);
      cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
      if (k % 20 == 0) samples.push_back(grey.clone());
      // Grey, as the pipeline gives the detectors.
      if (x.frames.size() < 100) x.frames.push_back(grey.clone());
    }
    // The background as a file, so each timing is one decoding pass, like decode
    // only.
    x.background = (tmp / "topocover_bench_bg.png").string();
    cv::imwrite(x.background, MedianBackground(samples));
    return x;
  }();
  return f;
}

bool Skip(benchmark::State& state, const Fixture& f) {
  const int c = static_cast<int>(state.range(0));
  state.SetLabel(kCodecs[c].name);
  if (!f.videos[c].empty()) return false;
  state.SkipWithError("this codec cannot be written here");
  return true;
}

// Decode only, as the tracking pipeline reads (luma through libavcodec).
void BM_DecodeOnly(benchmark::State& state) {
  const Fixture& f = Video();
  if (Skip(state, f)) return;
  long long n = 0;
  for (auto _ : state) {
    Result<VideoReader> reader = VideoReader::Open(f.videos[state.range(0)]);
    cv::Mat frame;
    while (reader->Read(&frame)) ++n;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}
// Decode only, as OpenCV reads (colour frames from cv::VideoCapture), for
// reference.
void BM_DecodeOnlyOpenCvCapture(benchmark::State& state) {
  const Fixture& f = Video();
  if (Skip(state, f)) return;
  long long n = 0;
  for (auto _ : state) {
    cv::VideoCapture cap(f.videos[state.range(0)], cv::CAP_FFMPEG);
    cv::Mat frame;
    while (cap.read(frame)) ++n;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}

void Track(benchmark::State& state, Detector detector) {
  const Fixture& f = Video();
  if (Skip(state, f)) return;
  TrackVideoOptions o;
  o.detector = detector;
  o.background_path = f.background;
  long long n = 0, tracked = 0;
  for (auto _ : state) {
    Result<TrackVideoResult> r = TrackVideo(f.videos[state.range(0)], &f.floor, o);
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
// One codec after another, each codec's three benchmarks together.
void Codecs(benchmark::internal::Benchmark* b) {
  for (int c = 0; c < kCodecCount; ++c) b->Arg(c);
}
// Wall time: FFmpeg decodes some codecs on several threads.
BENCHMARK(BM_DecodeOnly)->Apply(Codecs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DecodeOnlyOpenCvCapture)
    ->Apply(Codecs)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TrackTopocover)->Apply(Codecs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackOpenCvHoughCircles)
    ->Apply(Codecs)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The detectors alone, on 100 decoded frames in memory (a fresh tracker each pass,
// so each pass starts with a whole-frame search, like a video).
void BM_DetectOnlyTopocover(benchmark::State& state) {
  const Fixture& f = Video();
  const cv::Mat background = cv::imread(f.background, cv::IMREAD_GRAYSCALE);
  long long n = 0, tracked = 0;
  for (auto _ : state) {
    Tracker tracker(TrackerOptions{}, background, &f.floor);
    tracked = 0;
    for (std::size_t k = 0; k < f.frames.size(); ++k) {
      tracked +=
          tracker.Process(f.frames[k], static_cast<long long>(k), k / 15.0).lost ? 0 : 1;
      ++n;
    }
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
  state.counters["tracked"] = static_cast<double>(tracked);
}
void BM_DetectOnlyHoughCircles(benchmark::State& state) {
  const Fixture& f = Video();
  long long n = 0, tracked = 0;
  for (auto _ : state) {
    tracked = 0;
    for (const cv::Mat& frame : f.frames) {
      tracked += HoughCirclesBaseline(frame, f.radius_px) ? 1 : 0;
      ++n;
    }
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
  state.counters["tracked"] = static_cast<double>(tracked);
}
BENCHMARK(BM_DetectOnlyTopocover)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DetectOnlyHoughCircles)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace topocover

BENCHMARK_MAIN();
