// topocover render: synthetic overhead videos of a robot following a truth, through a
// calibrated camera, to test the tracker and the evaluation on.
#include "topocover/calibration/camera_yaml.h"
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
  double fps = 15.0, occlusion_start = 0.0, occlusion = 0.0, noise = 2.0, flicker = 0.03;
  double height_mm = 0.0;
  double drift = 0.0, shadow_darkness = 0.0, shadow_blur_mm = 6.0;
  std::vector<double> shadow_offset_mm{0.0, 0.0};
  double arm_start = 0.0, arm = 0.0, exposure = 0.03;
  std::uint64_t seed = 1;
};

int RunRender(const RenderArgs& a) {
  Result<std::vector<TruthPose>> truth = LoadTruthCsv(a.truth);
  if (!truth) return Fail("render", kExitBadInput, truth.error().ToString());
  Result<FloorCalibration> floor = ReadFloorYaml(a.floor);
  if (!floor) return Fail("render", kExitBadInput, floor.error().ToString());
  if (!a.camera.empty()) {
    // Intrinsics from a chessboard calibration replace the floor file's.
    Result<CameraIntrinsics> c = ReadCameraYaml(a.camera);
    if (!c) return Fail("render", kExitBadInput, c.error().ToString());
    floor->camera = *c;
  }
  cv::Mat background = cv::imread(a.background, cv::IMREAD_COLOR);
  if (background.empty()) {
    return Fail("render", kExitBadInput, a.background + ": cannot read the background");
  }
  std::vector<FloorDisc> discs;
  std::vector<FloorWall> walls;
  double wall_mm = 0;
  if (!a.arena.empty()) {
    // The arena's obstacles on the floor (its origin applied), drawn as thick as the
    // arena says its walls are.
    Result<Environment> env = LoadEnvironmentFile(a.arena);
    if (!env) return Fail("render", kExitBadInput, env.error().ToString());
    Result<Arena> arena = ArenaFromEnvironment(*env);
    if (!arena) return Fail("render", kExitBadInput, arena.error().ToString());
    for (const ArenaWall& w : arena->walls) {
      walls.push_back({w.a_mm, w.b_mm});
      wall_mm = w.thickness_mm;
    }
    for (const ArenaDisc& d : arena->discs) discs.push_back({d.centre_mm, d.radius_mm});
  }
  // A wall's surface (zero thickness) is drawn 2 mm wide, so that it shows.
  DrawFloorShapes(&background, *floor, discs, walls, 70, std::max(wall_mm, 2.0));
  if (a.distractors > 0) {
    DrawFloorShapes(&background, *floor,
                    RandomDistractors(a.distractors, 55.0, 350.0, a.seed + 1), {}, 110);
  }
  RenderOptions o;
  o.fps = a.fps;
  o.robot_height_mm = a.height_mm;
  o.occlusion_start_s = a.occlusion_start;
  o.occlusion_s = a.occlusion;
  o.noise_sigma = a.noise;
  o.flicker = a.flicker;
  o.exposure_s = a.exposure;
  o.brightness_drift = a.drift;
  o.shadow_darkness = a.shadow_darkness;
  o.shadow_blur_mm = a.shadow_blur_mm;
  o.shadow_offset_mm = {a.shadow_offset_mm[0], a.shadow_offset_mm[1]};
  o.arm_start_s = a.arm_start;
  o.arm_s = a.arm;
  o.seed = a.seed;
  Result<RenderSummary> s = RenderVideo(*truth, *floor, background, o, a.out);
  if (!s) return Fail("render", kExitBadInput, s.error().ToString());
  const std::string truth_px = a.out + ".truth.csv";
  if (Status w = WriteTruthPixelsCsv(truth_px, s->truth_px); !w) {
    return Fail("render", kExitFailure, w.error().ToString());
  }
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
  ren->add_option(
         "--distractors", r->distractors,
         "Static robot-sized grey discs on the floor (within 350 mm of the origin)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  ren->add_option("--fps", r->fps, "Frame rate")->capture_default_str();
  ren->add_option("--robot-height-mm", r->height_mm,
                  "The robot is a cylinder this tall (its top and side in parallax)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  ren->add_option("--occlusion-start", r->occlusion_start, "Occlusion start, s")
      ->capture_default_str();
  ren->add_option("--occlusion", r->occlusion, "Occlusion length, s (0: none)")
      ->capture_default_str();
  ren->add_option("--noise", r->noise, "Sensor noise sigma, grey levels")
      ->capture_default_str();
  ren->add_option("--flicker", r->flicker, "Flicker amplitude (relative)")
      ->capture_default_str();
  ren->add_option("--exposure", r->exposure,
                  "Exposure, s: the robot is blurred over its motion in this time")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  ren->add_option("--drift", r->drift,
                  "The light falls by this fraction from the first frame to the last")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  ren->add_option("--shadow-darkness", r->shadow_darkness,
                  "A shadow moving with the robot darkens the floor by this fraction "
                  "(0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  ren->add_option("--shadow-offset-mm", r->shadow_offset_mm,
                  "The shadow's displacement from the robot's base on the floor, X Y")
      ->expected(2)
      ->delimiter(',')
      ->capture_default_str();
  ren->add_option("--shadow-blur-mm", r->shadow_blur_mm, "The shadow rim's blur (sigma)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1000.0));
  ren->add_option("--arm-start", r->arm_start,
                  "A person's arm reaches in from the left at this time, s")
      ->capture_default_str();
  ren->add_option("--arm", r->arm, "How long the arm is in view, s (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  ren->add_option("--seed", r->seed, "Noise seed")->capture_default_str();
  ren->add_option("--out", r->out, "Video to write (.avi, MJPG) or frames/%05d.png")
      ->required();
  return [r]() { return RunRender(*r); };
}

}  // namespace topocover::cli
