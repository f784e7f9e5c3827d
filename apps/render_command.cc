// topocover render: synthetic overhead videos of a robot following a truth, through a
// calibrated camera, to test the tracker and the evaluation on.
#include "topocover/calibration/floor.h"
#include "topocover/environment/arena.h"
#include "topocover/environment/environment_format.h"
#include "topocover/vision/renderer.h"

#include "cli.h"
#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

int Fail(const char* cmd, int code, const std::string& m) {
  std::cerr << "topocover " << cmd << ": " << m << "\n";
  return code;
}

struct RenderArgs {
  std::string truth, floor, background, out, arena, camera;
  int distractors = 0;
  std::vector<int> distractor_rgb{110, 110, 110};
  std::vector<double> shadow_offset_mm{0.0, 0.0};
  RenderOptions render;
};

int RunRender(RenderArgs a) {
  Result<std::vector<TruthPose>> truth = LoadTruthCsv(a.truth);
  if (!truth)
    return Fail("render", kExitBadInput, "--truth: " + truth.error().ToString());
  // Intrinsics from a chessboard calibration (--camera) replace the floor file's.
  Result<FloorCalibration> floor = ReadFloorWithCamera(a.floor, a.camera);
  if (!floor) return Fail("render", kExitBadInput, floor.error().ToString());
  cv::Mat background = cv::imread(a.background, cv::IMREAD_COLOR);
  if (background.empty())
    return Fail("render", kExitBadInput,
                "--background: " + a.background + ": cannot read");
  if (!a.arena.empty()) {
    Result<Environment> env = LoadEnvironmentFile(a.arena);
    if (!env) return Fail("render", kExitBadInput, "--arena: " + env.error().ToString());
    Result<Arena> arena = ArenaFromEnvironment(*env);
    if (!arena)
      return Fail("render", kExitBadInput, "--arena: " + arena.error().ToString());
    DrawArenaShapes(&background, *floor, *arena);
  }
  if (a.distractors > 0) {
    DrawFloorShapes(
        &background, *floor,
        RandomDistractors(a.distractors, 55.0, 350.0, a.render.seed + 1), {},
        cv::Scalar(a.distractor_rgb[2], a.distractor_rgb[1], a.distractor_rgb[0]));
  }
  a.render.shadow_offset_mm = {a.shadow_offset_mm[0], a.shadow_offset_mm[1]};
  Result<RenderSummary> s = RenderVideo(*truth, *floor, background, a.render, a.out);
  if (!s) return Fail("render", kExitBadInput, s.error().ToString());
  const std::string truth_px = a.out + ".truth.csv";
  if (Status w = WriteTruthPixelsCsv(truth_px, s->truth_px); !w)
    return Fail("render", kExitFailure, w.error().ToString());
  fmt::print("topocover render: {} frames to {}, truth in pixels {}\n", s->frames, a.out,
             truth_px);
  return kExitOk;
}

}  // namespace

Runner AddRenderCommand(CLI::App& app) {
  auto r = std::make_shared<RenderArgs>();
  CLI::App* ren = app.add_subcommand(
      "render", "Render an overhead video of a robot following a truth");
  ren->add_option("--truth", r->truth, "Truth CSV: t_s, x_mm, y_mm, theta_rad")
      ->required();
  ren->add_option("--floor", r->floor, "floor.yml (camera and floor)")->required();
  ren->add_option("--background", r->background, "Background image of the arena")
      ->required();
  ren->add_option("--arena", r->arena,
                  "Arena environment (units mm, origin X Y): obstacles drawn");
  ren->add_option("--camera", r->camera,
                  "Intrinsics (OpenCV YAML) replacing the floor file's");
  ren->add_option("--distractors", r->distractors,
                  "Static robot-sized discs on the floor (within 350 mm of the origin)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  ren->add_option("--distractor-colour", r->distractor_rgb,
                  "The discs' colour, R,G,B (0 to 255 each; 150,0,0 is a red of the "
                  "robot's grey)")
      ->expected(3)
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(0, 255));
  ren->add_option("--fps", r->render.fps, "Frame rate")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 1000.0));
  ren->add_option("--robot-height-mm", r->render.robot_height_mm,
                  "The robot is a cylinder this tall (its top and side in parallax)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  ren->add_option("--mark-height-mm", r->render.mark_height_mm,
                  "The heading mark drawn at this height above the floor (default: on "
                  "the robot's top)")
      ->check(CLI::Range(0.0, 10000.0));
  ren->add_option("--occlusion-start", r->render.occlusion_start_s, "Occlusion start, s")
      ->capture_default_str();
  ren->add_option("--occlusion", r->render.occlusion_s, "Occlusion length, s (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  ren->add_option("--noise", r->render.noise_sigma, "Sensor noise sigma, grey levels")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  ren->add_option("--flicker", r->render.flicker, "Flicker amplitude (relative)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  ren->add_option("--exposure", r->render.exposure_s,
                  "Exposure, s: the robot is blurred over its motion in this time")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  ren->add_option("--drift", r->render.brightness_drift,
                  "The light falls by this fraction from the first frame to the last")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  ren->add_option("--shadow-darkness", r->render.shadow_darkness,
                  "A shadow moving with the robot darkens the floor by this fraction "
                  "(0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  ren->add_option("--shadow-offset-mm", r->shadow_offset_mm,
                  "The shadow's displacement from the robot's base on the floor, X Y")
      ->expected(2)
      ->delimiter(',')
      ->capture_default_str();
  ren->add_option("--shadow-blur-mm", r->render.shadow_blur_mm,
                  "The shadow rim's blur (sigma)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1000.0));
  ren->add_option("--arm-start", r->render.arm_start_s,
                  "A person's arm reaches in from the left at this time, s")
      ->capture_default_str();
  ren->add_option("--arm", r->render.arm_s, "How long the arm is in view, s (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  ren->add_option("--seed", r->render.seed, "Noise seed")
      ->capture_default_str()
      ->check(Seed());
  ren->add_option("--out", r->out, "Video to write (.avi, MJPG) or frames/%05d.png")
      ->required();
  return [r]() { return RunRender(*r); };
}

}  // namespace topocover::cli
