// The 95% intervals of C and L against truth computed in closed form, over 20 seeded
// rendered trials as a user runs them (`topocover calibrate floor`, `render`,
// `evaluate`). Each trial has its own lens (the overhead camera's fit with its focal
// length and distortion changed), its own calibration points (the dataset's floor
// points projected through that lens, with 0.3 px of noise, and fitted again: the
// evaluation uses the fit, the rendering the lens), its own zigzag (strips, extent,
// speed), sensor noise, motion blur and, in every other trial, a 1.5 s occlusion.
// Each interval must hold its truth in at least 18 of the 20.
#include "topocover/calibration/floor.h"

#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

namespace topocover {
namespace {

namespace fs = std::filesystem;
using testing::Topocover;

constexpr double kPi = std::numbers::pi;
constexpr double kR = 27.5;  // the robot's radius, mm
const std::string kOverhead = std::string(TOPOCOVER_DATASETS_DIR) + "/overhead-arena";

struct Zigzag {
  double x0, y0, y1;
  int strips;
  double speed;
};

// The truth at 100 Hz along the zigzag (strips 2r apart, joined at alternate ends);
// returns its length.
double WriteTruth(const fs::path& file, const Zigzag& z) {
  std::ofstream out(file);
  out << "t_s,x_mm,y_mm,theta_rad\n";
  double t = 0, length = 0, x = z.x0, y = z.y0;
  out << t << ',' << x << ',' << y << ",0\n";
  auto go = [&](double tx, double ty) {
    const double d = std::hypot(tx - x, ty - y);
    const int steps = std::max(1, static_cast<int>(std::ceil(d / (z.speed * 0.01))));
    const double xf = x, yf = y;
    for (int k = 1; k <= steps; ++k) {
      x = xf + (tx - xf) * k / steps;
      y = yf + (ty - yf) * k / steps;
      t += d / z.speed / steps;
      out << t << ',' << x << ',' << y << ',' << std::atan2(ty - yf, tx - xf) << '\n';
    }
    length += d;
  };
  for (int s = 0; s < z.strips; ++s) {
    go(z.x0 + s * 2 * kR, s % 2 == 0 ? z.y1 : z.y0);
    if (s + 1 < z.strips) go(z.x0 + (s + 1) * 2 * kR, s % 2 == 0 ? z.y1 : z.y0);
  }
  return length;
}

// A disc's sweep along the zigzag: the bands, each join's cap (2 r^2 + pi r^2 / 2),
// the free ends' half discs.
double SweptArea(const Zigzag& z) {
  return z.strips * 2 * kR * (z.y1 - z.y0) +
         (z.strips - 1) * (2 * kR * kR + kPi * kR * kR / 2) + kPi * kR * kR;
}

TEST(Intervals, HoldTheTruthInAtLeast18Of20RenderedTrials) {
  const fs::path dir = fs::temp_directory_path() / "topocover_intervals";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Result<std::vector<FloorCorrespondence>> real =
      LoadFloorPoints(kOverhead + "/calibrationPoints.xml");
  ASSERT_TRUE(real.ok());
  Result<FloorSummary> fitted = CalibrateFloor(*real, FloorOptions{}, nullptr, false);
  ASSERT_TRUE(fitted.ok());
  {
    std::ofstream env(dir / "arena.env");
    env << "units mm\nsize 440 440\norigin -220 -220\n";
  }
  const double coverable = 440.0 * 440.0 - (4 - kPi) * kR * kR;
  int c_hits = 0, l_hits = 0;
  const int trials = 20;
  std::printf("seed  C truth  C interval         L truth  L interval\n");
  for (int seed = 1; seed <= trials; ++seed) {
    std::mt19937_64 rng(seed);
    auto uniform = [&](double lo, double hi) {
      return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    // The lens.
    FloorSummary lens = *fitted;
    CameraIntrinsics& cam = lens.calibration.camera;
    const double f = 1 + uniform(-0.02, 0.02);
    cam.fx *= f;
    cam.fy *= f;
    cam.distortion[0] *= 1 + uniform(-0.15, 0.15);
    cam.distortion[1] *= 1 + uniform(-0.15, 0.15);
    lens.calibration.covariance.clear();
    lens.calibration.parameter_names.clear();
    ASSERT_TRUE(WriteFloorYaml((dir / "lens.yml").string(), lens).ok());
    // Its calibration points, and their fit.
    {
      std::normal_distribution<double> noise(0.0, 0.3);
      std::ofstream pts(dir / "points.csv");
      pts << "x_mm,y_mm,u_px,v_px\n";
      pts.precision(10);
      for (const FloorCorrespondence& c : *real) {
        const Point2d px = FloorToImage(lens.calibration, c.floor_mm);
        pts << c.floor_mm.x << ',' << c.floor_mm.y << ',' << px.x + noise(rng) << ','
            << px.y + noise(rng) << '\n';
      }
    }
    auto r = Topocover("calibrate floor --points " + (dir / "points.csv").string() +
                       " --out " + (dir / "fit.yml").string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    // The trial.
    const Zigzag z{-220 + kR + uniform(0, 20), -190 + uniform(0, 30),
                   190 - uniform(0, 30), 4 + static_cast<int>(uniform(0, 3)),
                   uniform(35, 60)};
    const double length = WriteTruth(dir / "truth.csv", z);
    const double duration = length / z.speed;
    std::string options = " --seed " + std::to_string(seed) + " --noise " +
                          std::to_string(uniform(1, 3)) + " --exposure " +
                          std::to_string(uniform(0.01, 0.06));
    if (seed % 2 == 0) {
      options += " --occlusion-start " + std::to_string(uniform(0.1, 0.8) * duration) +
                 " --occlusion 1.5";
    }
    r = Topocover("render --truth " + (dir / "truth.csv").string() + " --floor " +
                  (dir / "lens.yml").string() + " --background " + kOverhead +
                  "/background.png --arena " + (dir / "arena.env").string() + " --out " +
                  (dir / "run.avi").string() + options);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    r = Topocover("evaluate " + (dir / "run.avi").string() + " --floor " +
                      (dir / "fit.yml").string() + " --arena " +
                      (dir / "arena.env").string() + " --out " + (dir / "ev").string() +
                      " --json",
                  false);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const double swept = SweptArea(z);
    const double c = swept / coverable, l = length / (swept / (2 * kR));
    const double c_lo = j["C_interval"][0], c_hi = j["C_interval"][1];
    const double l_lo = j["L_interval"][0], l_hi = j["L_interval"][1];
    const bool c_in = c_lo <= c && c <= c_hi, l_in = l_lo <= l && l <= l_hi;
    c_hits += c_in;
    l_hits += l_in;
    std::printf("%4d  %.4f  [%.4f, %.4f] %s  %.4f  [%.4f, %.4f] %s\n", seed, c, c_lo,
                c_hi, c_in ? "in " : "OUT", l, l_lo, l_hi, l_in ? "in " : "OUT");
  }
  std::printf("C held in %d of %d, L in %d of %d\n", c_hits, trials, l_hits, trials);
  EXPECT_GE(c_hits, 18);
  EXPECT_GE(l_hits, 18);
}

}  // namespace
}  // namespace topocover
