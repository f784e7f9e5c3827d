// Fidelity: rendered trials whose C and L are known in closed form (computed here,
// not by the evaluator's code), through `topocover render` and `topocover evaluate`
// as a user runs them. C within 0.2 points and L within 1% of the truth, on a square
// arena (a flat robot and one 30 mm tall) and on a round one whose
// file's grid is larger than the camera's view; each truth inside its interval. Videos at
// 30 frames a second: at 15 the chords between frames cut each turn's corner, which alone
// takes about 0.1 points of C (docs/evaluation.md, "Fidelity"). The appearance
// composite within 1 point of the truth, and its IoU with the path composite at least
// 0.97, on a cluttered floor (floor features, an occluder, a shadow, light drift), over
// red floor features of the robot's own grey, and for a 30 mm tall robot over floor
// features.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace {

namespace fs = std::filesystem;
using topocover::testing::Topocover;

constexpr double kPi = std::numbers::pi;
constexpr double kR = 27.5;  // the robot's radius, mm
const std::string kOverhead = std::string(TOPOCOVER_DATASETS_DIR) + "/overhead-arena";

// A boustrophedon of `n` strips `spacing` apart (2r unless given) from y0 to y1
// starting at x0, joined at alternate ends, written as a truth at 40 mm/s; returns the
// path's length.
double WriteZigzag(const fs::path& file, double x0, double y0, double y1, int n,
                   double spacing = 2 * kR) {
  std::ofstream out(file);
  out << "t_s,x_mm,y_mm,theta_rad\n";
  double t = 0, length = 0;
  const double speed = 40, dt = 0.01;
  double x = x0, y = y0;
  out << t << ',' << x << ',' << y << ",0\n";
  auto go = [&](double tx, double ty) {
    const double d = std::hypot(tx - x, ty - y);
    const int steps = std::max(1, static_cast<int>(std::ceil(d / (speed * dt))));
    const double x_from = x, y_from = y;
    for (int k = 1; k <= steps; ++k) {
      x = x_from + (tx - x_from) * k / steps;
      y = y_from + (ty - y_from) * k / steps;
      t += d / speed / steps;
      out << t << ',' << x << ',' << y << ',' << std::atan2(ty - y_from, tx - x_from)
          << '\n';
    }
    length += d;
  };
  for (int s = 0; s < n; ++s) {
    go(x0 + s * spacing, s % 2 == 0 ? y1 : y0);
    if (s + 1 < n) go(x0 + (s + 1) * spacing, s % 2 == 0 ? y1 : y0);
  }
  return length;
}

// The area a disc of radius r sweeps along that zigzag (strips at least 2r apart): 2r
// times the path's length, the two free ends' half discs, and at each of the 2 (n - 1)
// right-angle corners the outer quarter disc less the inner square counted twice
// (pi r^2 / 4 - r^2). For strips 2r apart: the bands, and each join's cap
// 2 r^2 + pi r^2 / 2.
double ZigzagSweptArea(double y0, double y1, int n, double spacing = 2 * kR) {
  const double length = n * (y1 - y0) + (n - 1) * spacing;
  return 2 * kR * length + kPi * kR * kR + 2 * (n - 1) * (kPi * kR * kR / 4 - kR * kR);
}

struct Truth {
  double c = 0, l = 0;
};

// The coverable area over dx is ||Pm||; L = ||Pa|| / (C ||Pm||).
Truth TruthOf(double swept_mm2, double coverable_mm2, double length_mm) {
  return {swept_mm2 / coverable_mm2, length_mm / (swept_mm2 / (2 * kR))};
}

class Fidelity : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("topocover_fidelity_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto r =
        Topocover("calibrate floor --points " + kOverhead +
                  "/calibrationPoints.xml --out " + (dir_ / "floor.yml").string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }

  // `scene`: more of the renderer's flags (floor features, an occluder, a shadow).
  nlohmann::json RenderAndEvaluate(const fs::path& arena, double height_mm = 0,
                                   const std::string& scene = "") {
    const std::string height = " --robot-height-mm " + std::to_string(height_mm);
    auto r = Topocover("render --truth " + (dir_ / "truth.csv").string() + " --floor " +
                       (dir_ / "floor.yml").string() + " --background " + kOverhead +
                       "/background.png --arena " + arena.string() + " --out " +
                       (dir_ / "run.avi").string() + height + " --fps 30 " + scene);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    r = Topocover("evaluate " + (dir_ / "run.avi").string() + " --floor " +
                      (dir_ / "floor.yml").string() + " --arena " + arena.string() +
                      " --out " + (dir_ / "ev").string() + " --json" + height,
                  false);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
  }

  // C within 0.2 percentage points, L within 1%, and each truth inside its interval.
  void ExpectTruth(const nlohmann::json& j, const Truth& truth) {
    ASSERT_TRUE(j.contains("C") && j["L"].is_number()) << j.dump();
    const double c = j["C"], l = j["L"];
    std::printf(
        "C %.4f (truth %.4f, interval %.4f to %.4f), L %.4f (truth %.4f, interval %.4f "
        "to %.4f)\n",
        c, truth.c, j["C_interval"][0].get<double>(), j["C_interval"][1].get<double>(), l,
        truth.l, j["L_interval"][0].get<double>(), j["L_interval"][1].get<double>());
    EXPECT_NEAR(c, truth.c, 0.002);
    EXPECT_NEAR(l, truth.l, 0.01 * truth.l);
    EXPECT_LE(j["C_interval"][0].get<double>(), truth.c);
    EXPECT_GE(j["C_interval"][1].get<double>(), truth.c);
    EXPECT_LE(j["L_interval"][0].get<double>(), truth.l);
    EXPECT_GE(j["L_interval"][1].get<double>(), truth.l);
  }

  // The appearance composite's C within 1 point of the truth, and its IoU with the
  // path composite at least 0.97.
  void ExpectAppearance(const nlohmann::json& j, const Truth& truth) {
    ASSERT_TRUE(j.contains("composites")) << j.dump();
    const double c = j["composites"]["appearance"]["C"], iou = j["composites"]["iou"];
    std::printf("appearance C %.4f (truth %.4f), IoU %.3f, %lld of %lld frames lost\n", c,
                truth.c, iou, j["lost"].get<long long>(), j["frames"].get<long long>());
    EXPECT_NEAR(c, truth.c, 0.01);
    EXPECT_GE(iou, 0.97);
  }

  fs::path dir_;
};

TEST_F(Fidelity, ASquareArena) {
  // 440 x 440 mm around the camera's floor origin; 6 strips from y = -190 to 190.
  {
    std::ofstream env(dir_ / "arena.env");
    env << "units mm\nsize 440 440\norigin -220 -220\n";
  }
  const double length = WriteZigzag(dir_ / "truth.csv", -220 + kR, -190, 190, 6);
  const double coverable = 440.0 * 440.0 - (4 - kPi) * kR * kR;
  ExpectTruth(RenderAndEvaluate(dir_ / "arena.env"),
              TruthOf(ZigzagSweptArea(-190, 190, 6), coverable, length));
}

TEST_F(Fidelity, ASquareArenaAndARobot30mmTall) {
  // As above, the robot a 30 mm cylinder seen in parallax, evaluated at its height:
  // its top and its base are fitted together (docs/vision.md), both intervals hold
  // the truth.
  {
    std::ofstream env(dir_ / "arena.env");
    env << "units mm\nsize 440 440\norigin -220 -220\n";
  }
  const double length = WriteZigzag(dir_ / "truth.csv", -220 + kR, -190, 190, 6);
  const double coverable = 440.0 * 440.0 - (4 - kPi) * kR * kR;
  ExpectTruth(RenderAndEvaluate(dir_ / "arena.env", 30),
              TruthOf(ZigzagSweptArea(-190, 190, 6), coverable, length));
}

TEST_F(Fidelity, ARoundArenaWhoseGridIsLargerThanTheView) {
  // A 180-gon of circumradius 400 mm around the floor origin in a 1000 mm square
  // grid, whose corners the camera does not see; 8 strips from y = -250 to 250 lie
  // inside it.
  const int sides = 180;
  const double radius = 400;
  {
    std::ofstream env(dir_ / "arena.env");
    env << "units mm\nsize 1000 1000\norigin -500 -500\n";
    for (int k = 0; k < sides; ++k) {
      const double a0 = 2 * kPi * k / sides, a1 = 2 * kPi * (k + 1) / sides;
      env << "line " << 500 + radius * std::cos(a0) << ' ' << 500 + radius * std::sin(a0)
          << ' ' << 500 + radius * std::cos(a1) << ' ' << 500 + radius * std::sin(a1)
          << '\n';
    }
  }
  const double length = WriteZigzag(dir_ / "truth.csv", -7 * kR, -250, 250, 8);
  // The polygon shrunk by r and grown back: its area, perimeter times r, pi r^2.
  const double apothem = radius * std::cos(kPi / sides) - kR;
  const double side = 2 * apothem * std::tan(kPi / sides);
  const double coverable = sides * apothem * apothem * std::tan(kPi / sides) +
                           sides * side * kR + kPi * kR * kR;
  ExpectTruth(RenderAndEvaluate(dir_ / "arena.env"),
              TruthOf(ZigzagSweptArea(-250, 250, 8), coverable, length));
}

// The appearance composite counts the robot and nothing else, on a cluttered floor:
// the robot's rims cross two red discs whose grey is its own (in grey alone its
// silhouette has notches there; in colour it is whole), a shadow moves with it (35%
// darker, 12 mm and 8 mm off its base), an object hides it for a second, and the light
// falls by 20% over the video. Strips 80 mm apart, so that each disc is crossed by a
// rim only.
const std::string kCluttered =
    "--distractors 4 --distractor-colour 150,0,0 --occlusion-start 20 --occlusion 1 "
    "--shadow-darkness 0.35 --shadow-offset-mm 12,8 --drift 0.2";

TEST_F(Fidelity, TheAppearanceCompositeOnAClutteredFloor) {
  {
    std::ofstream env(dir_ / "arena.env");
    env << "units mm\nsize 560 560\norigin -280 -280\n";
  }
  const double length = WriteZigzag(dir_ / "truth.csv", -240, -240, 240, 7, 80);
  const double coverable = 560.0 * 560.0 - (4 - kPi) * kR * kR;
  const Truth truth = TruthOf(ZigzagSweptArea(-240, 240, 7, 80), coverable, length);
  const nlohmann::json j = RenderAndEvaluate(dir_ / "arena.env", 0, kCluttered);
  ExpectAppearance(j, truth);
  // The path composite within the suite's goal of 0.5 points (the second hidden here
  // may span a turn, which the straight bridge over the gap cuts).
  ASSERT_TRUE(j.contains("C"));
  EXPECT_NEAR(j["C"].get<double>(), truth.c, 0.005);
}

TEST_F(Fidelity, TheAppearanceCompositeOfARobot30mmTallOverFloorFeatures) {
  // Its top is placed on the floor from its height: parallax does not move it.
  {
    std::ofstream env(dir_ / "arena.env");
    env << "units mm\nsize 440 440\norigin -220 -220\n";
  }
  const double length = WriteZigzag(dir_ / "truth.csv", -220 + kR, -190, 190, 6);
  const double coverable = 440.0 * 440.0 - (4 - kPi) * kR * kR;
  ExpectAppearance(RenderAndEvaluate(dir_ / "arena.env", 30, "--distractors 4"),
                   TruthOf(ZigzagSweptArea(-190, 190, 6), coverable, length));
}

}  // namespace
