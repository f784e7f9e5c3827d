// topocover track VIDEO: the robot's path from overhead video.
#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/floor.h"
#include "topocover/environment/arena.h"
#include "topocover/environment/environment_format.h"
#include "topocover/vision/renderer.h"
#include "topocover/vision/track_video.h"

#include "cli.h"
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

struct TrackArgs {
  std::string video;
  std::string floor;
  std::string background;
  std::string detector = "topocover";
  std::string truth;
  std::string out;
  std::string overlay;
  std::string overlay_video;
  std::string mark = "none";
  double mark_offset = 0.45;
  std::string camera;
  int smooth = 1;
  double diameter_mm = 55.0;
  double height_mm = 0.0;
  double radius_px = 0.0;
  double fps = 15.0;
  bool json = false;
};

int Fail(const char* cmd, int code, const std::string& m) {
  std::cerr << "topocover " << cmd << ": " << m << "\n";
  return code;
}

int RunTrack(const TrackArgs& a) {
  std::optional<FloorCalibration> floor;
  if (!a.floor.empty()) {
    Result<FloorCalibration> f = ReadFloorYaml(a.floor);
    if (!f) return Fail("track", kExitBadInput, f.error().ToString());
    floor = *f;
  }
  if (!a.camera.empty()) {
    if (!floor)
      return Fail("track", kExitBadInput, "--camera needs --floor (the camera's pose)");
    Result<CameraIntrinsics> c = ReadCameraYaml(a.camera);
    if (!c) return Fail("track", kExitBadInput, c.error().ToString());
    floor->camera = *c;
  }
  TrackVideoOptions o;
  if (a.smooth < 1 || a.smooth % 2 == 0 || a.smooth > 101) {
    return Fail("track", kExitBadInput,
                "--smooth: expected an odd number of frames from 1 to 101, got " +
                    std::to_string(a.smooth));
  }
  o.smoothing_frames = a.smooth;
  if (a.mark == "bright") {
    o.tracker.mark_polarity = 1;
  } else if (a.mark == "dark") {
    o.tracker.mark_polarity = -1;
  } else if (a.mark != "none") {
    return Fail("track", kExitBadInput,
                "--mark: expected bright, dark or none, got '" + a.mark + "'");
  }
  if (!(a.mark_offset > 0 && a.mark_offset < 1)) {
    return Fail("track", kExitBadInput,
                "--mark-offset: expected a fraction of the radius in (0, 1), got " +
                    fmt::format("{}", a.mark_offset));
  }
  o.tracker.mark_offset = a.mark_offset;
  o.overlay_video_path = a.overlay_video;
  o.tracker.robot_diameter_mm = a.diameter_mm;
  o.tracker.robot_height_mm = a.height_mm;
  o.tracker.radius_px = a.radius_px;
  o.detector = a.detector == "opencv" ? Detector::kOpenCv : Detector::kTopocover;
  if (a.detector != "opencv" && a.detector != "topocover") {
    return Fail("track", kExitBadInput,
                "--detector: expected topocover or opencv, got '" + a.detector + "'");
  }
  o.background_path = a.background;
  o.sequence_fps = a.fps;
  if (isatty(STDERR_FILENO)) {
    o.progress = [](long long done, long long total, double s) {
      const double rate = done / std::max(s, 1e-9);
      if (total > 0) {
        std::cerr << fmt::format("\r{} / {} frames, {:.0f} frames/s, ETA {:.0f} s   ",
                                 done, total, rate,
                                 (total - done) / std::max(rate, 1e-9));
      } else {
        std::cerr << fmt::format("\r{} frames, {:.0f} frames/s   ", done, rate);
      }
    };
  }
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) return Fail("track", kExitFailure, a.out + ": cannot create: " + ec.message());
  Result<TrackVideoResult> r = TrackVideo(a.video, floor ? &*floor : nullptr, o);
  if (o.progress) std::cerr << "\n";
  if (!r) return Fail("track", kExitBadInput, r.error().ToString());
  // Write what was tracked before anything else can fail.
  const std::string csv = (fs::path(a.out) / "path.csv").string();
  const std::string tum = (fs::path(a.out) / "path.tum").string();
  if (Status s = WritePathCsv(csv, r->points); !s)
    return Fail("track", kExitFailure, s.error().ToString());
  if (Status s = WritePathTum(tum, r->points); !s)
    return Fail("track", kExitFailure, s.error().ToString());
  if (!a.overlay.empty()) {
    // The path over the background: tracked frames in green, with the detections'
    // circles every second.
    cv::Mat canvas =
        a.background.empty() ? cv::Mat() : cv::imread(a.background, cv::IMREAD_COLOR);
    if (canvas.empty()) {
      cv::VideoCapture cap(a.video, cv::CAP_FFMPEG);
      cap.read(canvas);
    }
    if (!canvas.empty()) {
      const TrackPoint* prev = nullptr;
      for (const TrackPoint& p : r->points) {
        if (p.lost) {
          prev = nullptr;
          continue;
        }
        if (prev) {
          cv::line(canvas, cv::Point2d(prev->u_px, prev->v_px),
                   cv::Point2d(p.u_px, p.v_px), cv::Scalar(0, 200, 0), 1, cv::LINE_AA);
        }
        if (p.frame % std::max<long long>(1, std::lround(r->video_fps)) == 0) {
          cv::circle(canvas, cv::Point2d(p.u_px, p.v_px), 3, cv::Scalar(0, 0, 255), 1,
                     cv::LINE_AA);
        }
        prev = &p;
      }
      if (!cv::imwrite(a.overlay, canvas))
        return Fail("track", kExitFailure, a.overlay + ": cannot write");
    }
  }
  nlohmann::json j;
  j["video"] = a.video;
  j["detector"] = a.detector;
  j["frames"] = r->frames;
  j["tracked"] = r->tracked;
  j["lost"] = r->lost;
  j["path_length_px"] = r->path_length_px;
  j["path_length_mm"] =
      r->path_length_mm ? nlohmann::json(*r->path_length_mm) : nlohmann::json(nullptr);
  j["headings"] =
      std::count_if(r->points.begin(), r->points.end(),
                    [](const TrackPoint& p) { return p.heading_rad.has_value(); });
  j["partial_outline_frames"] = r->partial;
  j["fps"] = r->processing_fps;
  j["video_fps"] = r->video_fps;
  if (r->damage) j["damage"] = *r->damage;
  if (!a.truth.empty()) {
    Result<TruthComparison> c = CompareWithTruth(r->points, a.truth);
    if (!c) return Fail("track", kExitBadInput, c.error().ToString());
    j["rms_px"] = c->rms_px;
    j["max_px"] = c->max_px;
    j["visible"] = c->visible;
    j["tracked_visible"] = c->tracked_visible;
    j["hidden"] = c->hidden;
    j["tracked_while_hidden"] = c->tracked_invisible;
    j["partly_visible"] = c->partly_visible;
    j["tracked_partly_visible"] = c->tracked_partly_visible;
    j["max_partly_visible_px"] = c->max_partly_visible_px;
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print(
        "topocover track: {} frames, {} tracked ({} from part of the outline), {} lost, "
        "{:.0f} frames/s\n",
        r->frames, r->tracked, r->partial, r->lost, r->processing_fps);
    fmt::print("  path length {:.1f} px{}\n", r->path_length_px,
               r->path_length_mm ? fmt::format(", {:.1f} mm", *r->path_length_mm) : "");
    if (j.contains("rms_px")) {
      fmt::print("  against the truth: RMS {:.3f} px, max {:.3f} px\n",
                 j["rms_px"].get<double>(), j["max_px"].get<double>());
    }
    fmt::print("  written: {}, {}\n", csv, tum);
  }
  if (r->damage) return Fail("track", kExitFailure, *r->damage);
  if (r->tracked == 0)
    return Fail("track", kExitFailure, "robot not found in any frame of " + a.video);
  return kExitOk;
}

}  // namespace

Runner AddTrackCommand(CLI::App& app) {
  auto a = std::make_shared<TrackArgs>();
  CLI::App* cmd =
      app.add_subcommand("track", "Track the robot in an overhead video (circle Hough)");
  cmd->add_option("video", a->video,
                  "Video file, or a quoted image glob ('frames/*.png')")
      ->required();
  cmd->add_option("--floor", a->floor, "floor.yml (camera and floor): positions in mm");
  cmd->add_option("--robot-diameter-mm", a->diameter_mm, "Robot diameter on the floor")
      ->capture_default_str();
  cmd->add_option("--robot-height-mm", a->height_mm,
                  "Height of the robot's top above the floor: pixels are projected onto "
                  "that plane")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--radius-px", a->radius_px,
                  "Robot radius in pixels (without --floor)");
  cmd->add_option("--background", a->background,
                  "Background image (default: median of frames)");
  cmd->add_option("--detector", a->detector,
                  "topocover or opencv (HoughCircles on every frame)")
      ->capture_default_str();
  cmd->add_option("--truth", a->truth,
                  "Truth in pixels (render's .truth.csv): report errors");
  cmd->add_option("--fps", a->fps, "Frame rate of an image sequence")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Folder for path.csv and path.tum")->required();
  cmd->add_option("--camera", a->camera,
                  "Intrinsics (OpenCV YAML) replacing the floor file's");
  cmd->add_option("--smooth", a->smooth,
                  "Moving average over N tracked frames (odd; 1 = none)")
      ->capture_default_str();
  cmd->add_option("--overlay", a->overlay,
                  "PNG with the tracked path drawn over the background");
  cmd->add_option("--overlay-video", a->overlay_video,
                  "Write a video (MJPG AVI) of every frame with the detection drawn");
  cmd->add_option("--mark", a->mark,
                  "A mark on the robot's top towards its heading: bright, dark or none; "
                  "with one, path.csv gains the heading")
      ->capture_default_str();
  cmd->add_option("--mark-offset", a->mark_offset,
                  "The mark's centre from the robot's centre, in robot radii")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  return [a]() { return RunTrack(*a); };
}

}  // namespace topocover::cli
