// topocover track VIDEO: the robot's path from overhead video.
#include "topocover/calibration/floor.h"
#include "topocover/core/json_text.h"
#include "topocover/vision/track_report.h"
#include "topocover/vision/track_video.h"

#include "cli.h"
#include "progress.h"
#include <fmt/core.h>

#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct TrackArgs {
  std::string video;
  std::string floor;
  std::string camera;
  std::string truth;
  std::string out;
  std::string overlay;
  bool json = false;
  TrackVideoOptions track;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover track: " << m << "\n";
  return code;
}

int RunTrack(TrackArgs a) {
  std::optional<FloorCalibration> floor;
  if (!a.floor.empty()) {
    Result<FloorCalibration> f = ReadFloorWithCamera(a.floor, a.camera);
    if (!f) return Fail(kExitBadInput, f.error().ToString());
    floor = *f;
  } else if (!a.camera.empty()) {
    return Fail(kExitBadInput, "--camera needs --floor (the camera's pose)");
  }
  if (!floor && a.track.tracker.radius_px <= 0)
    return Fail(kExitBadInput,
                "give --radius-px or --floor (the robot's size in pixels)");
  if (ProgressShown()) {
    a.track.progress = [](long long done, long long total, double s) {
      ShowProgress(done, total, s, "frames");
    };
  }
  Result<TrackVideoResult> r = TrackVideo(a.video, floor ? &*floor : nullptr, a.track);
  if (a.track.progress) std::cerr << "\n";
  if (!r) return Fail(kExitBadInput, r.error().ToString());
  // Write what was tracked before anything else can fail.
  if (Status s = WriteTrackFolder(a.out, r->points); !s)
    return Fail(kExitFailure, "--out: " + s.error().ToString());
  if (!a.overlay.empty()) {
    if (Status s = WritePathOverlay(a.overlay, a.video, a.track.background_path, *r); !s)
      return Fail(kExitFailure, "--overlay: " + s.error().ToString());
  }
  std::optional<TruthComparison> truth;
  if (!a.truth.empty()) {
    Result<TruthComparison> c = CompareWithTruth(r->points, a.truth);
    if (!c) return Fail(kExitBadInput, "--truth: " + c.error().ToString());
    truth = *c;
  }
  const char* detector = a.track.detector == Detector::kOpenCv ? "opencv" : "topocover";
  if (a.json) {
    std::cout << JsonText(
                     TrackSummaryJson(*r, a.video, detector, truth ? &*truth : nullptr),
                     2)
              << "\n";
  } else {
    std::cout << TrackBriefReport(*r, truth ? &*truth : nullptr)
              << fmt::format("  written: {}/path.csv, path.tum\n", a.out);
  }
  if (r->damage) return Fail(kExitFailure, *r->damage);
  if (r->tracked == 0)
    return Fail(kExitFailure, "robot not found in any frame of " + a.video);
  return kExitOk;
}

}  // namespace

Runner AddTrackCommand(CLI::App& app) {
  auto a = std::make_shared<TrackArgs>();
  TrackVideoOptions& o = a->track;
  CLI::App* cmd =
      app.add_subcommand("track", "Track the robot in an overhead video (circle Hough)");
  cmd->add_option("video", a->video,
                  "Video file, or a quoted image glob ('frames/*.png')")
      ->required();
  cmd->add_option("--floor", a->floor, "floor.yml (camera and floor): positions in mm");
  cmd->add_option("--robot-diameter-mm", o.tracker.robot_diameter_mm,
                  "Robot diameter on the floor")
      ->capture_default_str();
  cmd->add_option("--robot-height-mm", o.tracker.robot_height_mm,
                  "Height of the robot's top above the floor: pixels are projected onto "
                  "that plane")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--radius-px", o.tracker.radius_px,
                  "Robot radius in pixels (without --floor)")
      ->check(CLI::Range(0.0, 1e5));
  cmd->add_option("--background", o.background_path,
                  "Background image (default: median of frames)");
  cmd->add_option("--detector", o.detector,
                  "topocover or opencv (HoughCircles on every frame)")
      ->transform(Choice<Detector>(
          {{"topocover", Detector::kTopocover}, {"opencv", Detector::kOpenCv}}))
      ->default_str("topocover");
  cmd->add_option("--truth", a->truth,
                  "Truth in pixels (render's .truth.csv): report errors");
  cmd->add_option("--fps", o.sequence_fps, "Frame rate of an image sequence")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", a->out, "Folder for path.csv and path.tum")->required();
  cmd->add_option("--camera", a->camera,
                  "Intrinsics (OpenCV YAML) replacing the floor file's");
  cmd->add_option("--smooth", o.smoothing_frames,
                  "Moving average over N tracked frames (odd; 1 = none)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            const int n = std::atoi(v.c_str());
            return n >= 1 && n <= 101 && n % 2 == 1
                       ? std::string()
                       : "expected an odd number of frames from 1 to 101, got " + v;
          },
          "ODD 1..101"));
  cmd->add_option("--overlay", a->overlay,
                  "PNG with the tracked path drawn over the background");
  cmd->add_option("--overlay-video", o.overlay_video_path,
                  "Write a video (MJPG AVI) of every frame with the detection drawn");
  cmd->add_option("--mark", o.tracker.mark_polarity,
                  "A mark on the robot's top towards its heading: bright, dark or none; "
                  "with one, path.csv gains the heading")
      ->transform(Choice<int>({{"bright", 1}, {"dark", -1}, {"none", 0}}))
      ->default_str("none");
  cmd->add_option("--mark-offset", o.tracker.mark_offset,
                  "The mark's centre from the robot's centre, in robot radii")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 0.99));
  cmd->add_option("--mark-height-mm", o.tracker.mark_height_mm,
                  "The mark's height above the floor where it is not on the robot's top "
                  "(needs --floor; default: on the top)")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  return [a]() { return RunTrack(*a); };
}

}  // namespace topocover::cli
