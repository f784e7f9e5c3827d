// Intrinsic calibration: against OpenCV on real images nobody here made (the 13
// left*.jpg views of Debian's opencv-doc), and on synthetic boards seen through
// known cameras.
#include "topocover/calibration/intrinsics.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <filesystem>
#include <random>

namespace topocover {
namespace {

namespace fs = std::filesystem;

const fs::path kOpenCvData = "/usr/share/doc/opencv-doc/examples/data";

std::vector<ChessboardView> LeftViews(const BoardSpec& board) {
  std::vector<ChessboardView> views;
  for (int k = 1; k <= 14; ++k) {
    if (k == 10) continue;  // there is no left10.jpg
    char name[32];
    std::snprintf(name, sizeof name, "left%02d.jpg", k);
    Result<ChessboardView> v = FindChessboard((kOpenCvData / name).string(), board);
    EXPECT_TRUE(v.ok()) << v.error().ToString();
    if (v) views.push_back(*v);
  }
  return views;
}

struct OpenCvFit {
  double rms;
  cv::Mat k, d;
};

OpenCvFit OpenCvCalibrate(const std::vector<ChessboardView>& views,
                          const BoardSpec& board, int flags) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const ChessboardView& v : views) {
    object.emplace_back();
    for (const Point3d& p : BoardPoints(board)) object.back().emplace_back(p.x, p.y, p.z);
    image.emplace_back();
    for (const Point2d& p : v.corners) image.back().emplace_back(p.x, p.y);
  }
  OpenCvFit fit;
  fit.k = cv::Mat::eye(3, 3, CV_64F);
  std::vector<cv::Mat> r, t;
  fit.rms = cv::calibrateCamera(object, image, cv::Size(views[0].width, views[0].height),
                                fit.k, fit.d, r, t, flags);
  return fit;
}

class LeftViewsTest : public ::testing::TestWithParam<bool> {};

TEST_P(LeftViewsTest, MatchesOpenCvOnTheSameCorners) {
  if (!fs::exists(kOpenCvData / "left01.jpg"))
    GTEST_FAIL() << "opencv-doc is not installed";
  const bool fix_aspect = GetParam();
  const BoardSpec board{9, 6, 25.0};
  const std::vector<ChessboardView> views = LeftViews(board);
  ASSERT_EQ(views.size(), 13u);
  IntrinsicsOptions options;
  options.fix_aspect_ratio = fix_aspect;
  Result<IntrinsicsSummary> ours = CalibrateIntrinsics(views, board, options);
  ASSERT_TRUE(ours.ok()) << ours.error().ToString();
  const OpenCvFit cv_fit =
      OpenCvCalibrate(views, board, fix_aspect ? cv::CALIB_FIX_ASPECT_RATIO : 0);
  SCOPED_TRACE(ours->BriefReport());
  EXPECT_NEAR(ours->rms_px, cv_fit.rms, 0.005 * cv_fit.rms);
  const double cv_params[4] = {cv_fit.k.at<double>(0, 0), cv_fit.k.at<double>(1, 1),
                               cv_fit.k.at<double>(0, 2), cv_fit.k.at<double>(1, 2)};
  const double our_params[4] = {ours->camera.fx, ours->camera.fy, ours->camera.cx,
                                ours->camera.cy};
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(ours->sigma[i], 0.0);
    EXPECT_LE(std::abs(our_params[i] - cv_params[i]), ours->sigma[i])
        << "parameter " << i;
  }
  if (fix_aspect) {
    EXPECT_DOUBLE_EQ(ours->camera.fx, ours->camera.fy);
  }
  // The second view is the known outlier (OpenCV's own file: 1.18 px against ~0.2).
  ASSERT_EQ(ours->outlier_views.size(), 1u);
  EXPECT_EQ(ours->outlier_views[0], 1);
}

INSTANTIATE_TEST_SUITE_P(AspectFreeAndFixed, LeftViewsTest,
                         ::testing::Values(false, true));

// Synthetic boards through a known camera, with Gaussian corner noise.
std::vector<ChessboardView> Synthetic(const CameraIntrinsics& cam, const BoardSpec& board,
                                      int views, double noise_px, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, noise_px);
  std::uniform_real_distribution<double> tilt(-0.5, 0.5), shift(-60, 60), dist(350, 600);
  std::vector<ChessboardView> out;
  const std::vector<Point3d> pts = BoardPoints(board);
  while (static_cast<int>(out.size()) < views) {
    const cv::Vec3d rvec(tilt(*rng), tilt(*rng), tilt(*rng) * 0.5);
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    const cv::Vec3d t(shift(*rng) - 100, shift(*rng) - 60, dist(*rng));
    ChessboardView v;
    v.width = cam.width;
    v.height = cam.height;
    bool inside = true;
    for (const Point3d& p : pts) {
      const cv::Vec3d c = r * cv::Vec3d(p.x, p.y, p.z) + t;
      Point2d px = Project(cam, {c[0], c[1], c[2]});
      px.x += noise(*rng);
      px.y += noise(*rng);
      inside = inside && px.x > 0 && px.y > 0 && px.x < cam.width && px.y < cam.height;
      v.corners.push_back(px);
    }
    if (inside) out.push_back(std::move(v));
  }
  return out;
}

struct SyntheticCase {
  std::array<double, 5> distortion;
  double noise_px;
  int views;
};

class SyntheticTest : public ::testing::TestWithParam<SyntheticCase> {};

TEST_P(SyntheticTest, RecoversTheCameraWithinTheNoise) {
  const SyntheticCase c = GetParam();
  CameraIntrinsics truth;
  truth.fx = 540;
  truth.fy = 535;
  truth.cx = 330;
  truth.cy = 245;
  truth.distortion = c.distortion;
  truth.width = 640;
  truth.height = 480;
  const BoardSpec board{9, 6, 25.0};
  std::mt19937 rng(1234);
  Result<IntrinsicsSummary> s =
      CalibrateIntrinsics(Synthetic(truth, board, c.views, c.noise_px, &rng), board);
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  // The fit's error is the noise (per point, both coordinates: sqrt(2) sigma), and
  // the parameters are within 4 sigma of the truth.
  EXPECT_NEAR(s->rms_px, std::sqrt(2.0) * c.noise_px, 0.15 * c.noise_px);
  const double truth_p[4] = {truth.fx, truth.fy, truth.cx, truth.cy};
  const double got[4] = {s->camera.fx, s->camera.fy, s->camera.cx, s->camera.cy};
  for (int i = 0; i < 4; ++i) {
    EXPECT_LE(std::abs(got[i] - truth_p[i]), 4 * s->sigma[i] + 1e-6) << "parameter " << i;
  }
  EXPECT_NEAR(s->camera.distortion[0], truth.distortion[0], 4 * s->sigma[4] + 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    DistortionsNoiseViews, SyntheticTest,
    ::testing::Values(SyntheticCase{{0, 0, 0, 0, 0}, 0.1, 10},
                      SyntheticCase{{-0.25, 0.08, 0.001, -0.0005, 0.0}, 0.2, 12},
                      SyntheticCase{{-0.3, 0.1, 0.0, 0.0, -0.02}, 0.5, 20},
                      SyntheticCase{{0.05, -0.02, 0.0, 0.0, 0.0}, 0.3, 6}));

TEST(Intrinsics, ReportedSigmasMatchTheObservedSpread) {
  CameraIntrinsics truth;
  truth.fx = 540;
  truth.fy = 540;
  truth.cx = 320;
  truth.cy = 240;
  truth.distortion = {-0.2, 0.05, 0, 0, 0};
  truth.width = 640;
  truth.height = 480;
  const BoardSpec board{9, 6, 25.0};
  std::mt19937 rng(99);
  // The same board poses, new noise every trial.
  std::mt19937 pose_rng(7);
  const std::vector<ChessboardView> clean = Synthetic(truth, board, 10, 0.0, &pose_rng);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<double> fx, cx;
  double sigma_fx = 0, sigma_cx = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    std::vector<ChessboardView> views = clean;
    for (ChessboardView& v : views) {
      for (Point2d& p : v.corners) {
        p.x += noise(rng);
        p.y += noise(rng);
      }
    }
    Result<IntrinsicsSummary> s = CalibrateIntrinsics(views, board);
    ASSERT_TRUE(s.ok());
    fx.push_back(s->camera.fx);
    cx.push_back(s->camera.cx);
    sigma_fx += s->sigma[0] / trials;
    sigma_cx += s->sigma[2] / trials;
  }
  auto spread = [](const std::vector<double>& v) {
    double m = 0, q = 0;
    for (double x : v) m += x / v.size();
    for (double x : v) q += (x - m) * (x - m) / (v.size() - 1);
    return std::sqrt(q);
  };
  EXPECT_GT(sigma_fx, spread(fx) / 1.5);
  EXPECT_LT(sigma_fx, spread(fx) * 1.5);
  EXPECT_GT(sigma_cx, spread(cx) / 1.5);
  EXPECT_LT(sigma_cx, spread(cx) * 1.5);
}

TEST(Intrinsics, TooFewViewsIsAnError) {
  const BoardSpec board;
  std::vector<ChessboardView> two(2);
  Result<IntrinsicsSummary> s = CalibrateIntrinsics(two, board);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("at least 3 views"), std::string::npos);
}

TEST(Chessboard, AnImageWithoutABoardSaysSo) {
  if (!fs::exists(kOpenCvData / "smarties.png"))
    GTEST_FAIL() << "opencv-doc is not installed";
  Result<ChessboardView> v =
      FindChessboard((kOpenCvData / "smarties.png").string(), BoardSpec{});
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().message.rfind("no 9x6 board", 0), 0u);
  EXPECT_FALSE(FindChessboard("/nonexistent.png", BoardSpec{}).ok());
}

}  // namespace
}  // namespace topocover
