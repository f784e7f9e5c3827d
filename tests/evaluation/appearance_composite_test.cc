// The appearance composite gated by the track counts the robot and nothing else. The
// frames are drawn here by hand in colour and split into luma and chroma as a camera's
// video is: a floor of grey 120, the robot's top a disc of grey 60.
#include "topocover/evaluation/appearance_composite.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

namespace topocover {
namespace {

constexpr double kR = 10.0;  // the robot's image radius, px
const Point2d kCentre{50.3, 40.7};
const double kTop = std::numbers::pi * kR * kR;  // 314 px
// A red whose grey is the robot's (0.299 x 200 = 59.8).
const cv::Scalar kRedOfTheRobotsGrey(0, 0, 200);

cv::Mat Floor(const cv::Scalar& bgr = cv::Scalar::all(120)) {
  return cv::Mat(100, 120, CV_8UC3, bgr);
}

// A disc drawn by pixel centres into `image`.
void DrawDisc(cv::Mat& image, const Point2d& c, double r, const cv::Scalar& bgr) {
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (std::hypot(x - c.x, y - c.y) <= r)
        image.at<cv::Vec3b>(y, x) =
            cv::Vec3b(static_cast<uchar>(bgr[0]), static_cast<uchar>(bgr[1]),
                      static_cast<uchar>(bgr[2]));
}
void DrawRobot(cv::Mat& frame, const Point2d& c = kCentre) {
  DrawDisc(frame, c, kR, cv::Scalar::all(60));
}

enum class Chroma { kFull, kSubsampled, kNone };

// The frame and the background as the tracking pass hands them over: luma, and the
// chroma planes at full resolution, subsampled 2 x 2 (4:2:0 video), or none (grey).
TrackFrame Frame(const cv::Mat& bgr, const cv::Mat& background_bgr,
                 Chroma chroma = Chroma::kFull) {
  TrackFrame f;
  cv::cvtColor(bgr, f.grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(background_bgr, f.background, cv::COLOR_BGR2GRAY);
  if (chroma == Chroma::kNone) return f;
  auto planes = [&](const cv::Mat& image, cv::Mat* cb, cv::Mat* cr) {
    cv::Mat ycrcb, p[3];
    cv::cvtColor(image, ycrcb, cv::COLOR_BGR2YCrCb);
    cv::split(ycrcb, p);
    *cr = p[1];
    *cb = p[2];
    if (chroma == Chroma::kSubsampled) {
      cv::resize(*cb, *cb, {}, 0.5, 0.5, cv::INTER_AREA);
      cv::resize(*cr, *cr, {}, 0.5, 0.5, cv::INTER_AREA);
    }
  };
  planes(bgr, &f.cb, &f.cr);
  planes(background_bgr, &f.background_cb, &f.background_cr);
  return f;
}

int Count(const cv::Mat& m) { return cv::countNonZero(m); }

// Pixels of the union farther than `r` from the robot's centre.
int Outside(const cv::Mat& united, double r) {
  int n = 0;
  for (int y = 0; y < united.rows; ++y)
    for (int x = 0; x < united.cols; ++x)
      if (united.at<uchar>(y, x) && std::hypot(x - kCentre.x, y - kCentre.y) > r) ++n;
  return n;
}

TEST(AppearanceComposite, TheRobotAloneIsItsTop) {
  for (Chroma chroma : {Chroma::kFull, Chroma::kSubsampled, Chroma::kNone}) {
    const cv::Mat background = Floor();
    cv::Mat frame = background.clone();
    DrawRobot(frame);
    AppearanceAccumulator acc;
    ASSERT_TRUE(acc.AddTracked(Frame(frame, background, chroma), kCentre, kR).ok());
    // pi r^2 = 314 px; a pixel more or less on the rim.
    EXPECT_NEAR(Count(acc.united()), kTop, 12) << static_cast<int>(chroma);
  }
}

TEST(AppearanceComposite, AShadowAndAnArmTouchingTheRobotAreNotCounted) {
  const cv::Mat background = Floor();
  cv::Mat frame = background.clone();
  // A shadow offset down-right, an arm reaching in from the left edge to the robot.
  DrawDisc(frame, {kCentre.x + 6, kCentre.y + 4}, kR, cv::Scalar::all(80));
  cv::rectangle(frame, cv::Rect(0, 36, 45, 8), cv::Scalar::all(30), cv::FILLED);
  DrawRobot(frame);
  AppearanceAccumulator acc;
  ASSERT_TRUE(acc.AddTracked(Frame(frame, background), kCentre, kR).ok());
  EXPECT_NEAR(Count(acc.united()), kTop, 12);
  EXPECT_EQ(Outside(acc.united(), kR), 0);
}

TEST(AppearanceComposite, AFloorFeatureOfTheRobotsGreyUnderItLeavesNoHole) {
  // A disc of the robot's grey on the floor, in the background, all under the robot's
  // top: there its top does not differ from the background.
  cv::Mat background = Floor();
  DrawDisc(background, {kCentre.x + 0.5, kCentre.y - 0.5}, 4, cv::Scalar::all(60));
  cv::Mat frame = background.clone();
  DrawRobot(frame);
  AppearanceAccumulator acc;
  ASSERT_TRUE(acc.AddTracked(Frame(frame, background), kCentre, kR).ok());
  EXPECT_NEAR(Count(acc.united()), kTop, 12);
}

TEST(AppearanceComposite, ARobotOverAFeatureOfItsGreyInAnotherColourStaysWhole) {
  // A red disc whose grey is the robot's, under a third of the robot's top at its
  // rim: in grey the robot has a notch there that no hull fills; its colour differs.
  cv::Mat background = Floor();
  DrawDisc(background, {kCentre.x + 14, kCentre.y}, 10, kRedOfTheRobotsGrey);
  cv::Mat frame = background.clone();
  DrawRobot(frame);
  for (Chroma chroma : {Chroma::kFull, Chroma::kSubsampled}) {
    AppearanceAccumulator acc;
    ASSERT_TRUE(acc.AddTracked(Frame(frame, background, chroma), kCentre, kR).ok());
    EXPECT_NEAR(Count(acc.united()), kTop, chroma == Chroma::kFull ? 12 : 20)
        << static_cast<int>(chroma);
  }
  AppearanceAccumulator grey;
  ASSERT_TRUE(grey.AddTracked(Frame(frame, background, Chroma::kNone), kCentre, kR).ok());
  EXPECT_LT(Count(grey.united()), 0.9 * kTop);
}

TEST(AppearanceComposite, AShadowWithTheFloorsColourTouchingTheRimIsNotTheRobot) {
  // A green floor; the robot's shadow (the floor at 60% of its light, its chroma
  // scaled with it) reaching beyond its rim; the top taken 3 px wider than its image
  // radius (blur): the shadow within that margin is floor, not robot.
  const cv::Scalar green(90, 160, 110);
  const cv::Mat background = Floor(green);
  cv::Mat frame = background.clone();
  DrawDisc(frame, {kCentre.x + 5, kCentre.y + 3}, kR, 0.6 * green);
  DrawRobot(frame);
  AppearanceOptions o;
  o.shape_margin_px = 3;
  AppearanceAccumulator acc(o);
  ASSERT_TRUE(acc.AddTracked(Frame(frame, background), kCentre, kR).ok());
  EXPECT_NEAR(Count(acc.united()), kTop, 12);
  EXPECT_EQ(Outside(acc.united(), kR + 0.5), 0);
  // Without the shadow test the margin's shadow is counted.
  o.shadow_min_ratio = 1;
  AppearanceAccumulator no_shadow_test(o);
  ASSERT_TRUE(no_shadow_test.AddTracked(Frame(frame, background), kCentre, kR).ok());
  EXPECT_GT(Outside(no_shadow_test.united(), kR + 0.5), 20);
}

TEST(AppearanceComposite, TheLightFallingIsNotTheRobot) {
  // The whole frame at 75% of the background's light (a drift): the floor differs by
  // 30 grey levels from the background, beyond the threshold, until the background is
  // brought to the frame's light.
  const cv::Mat background = Floor(cv::Scalar(110, 125, 120));
  cv::Mat frame = background * 0.75;
  DrawDisc(frame, kCentre, kR, cv::Scalar::all(40));
  AppearanceOptions o;
  o.shape_margin_px = 3;
  for (Chroma chroma : {Chroma::kFull, Chroma::kNone}) {
    AppearanceAccumulator acc(o);
    ASSERT_TRUE(acc.AddTracked(Frame(frame, background, chroma), kCentre, kR).ok());
    EXPECT_NEAR(Count(acc.united()), kTop, 12) << static_cast<int>(chroma);
    EXPECT_EQ(Outside(acc.united(), kR + 0.5), 0) << static_cast<int>(chroma);
  }
}

TEST(AppearanceComposite, AnOccluderElsewhereAndAFrameWithoutTheRobotAddNothing) {
  const cv::Mat background = Floor();
  cv::Mat frame = background.clone();
  cv::rectangle(frame, cv::Rect(90, 5, 25, 90), cv::Scalar(20, 200, 20), cv::FILLED);
  DrawRobot(frame);
  AppearanceAccumulator acc;
  ASSERT_TRUE(acc.AddTracked(Frame(frame, background), kCentre, kR).ok());
  const int robot = Count(acc.united());
  // The robot moved on but was not found where the track says: nothing added.
  cv::Mat empty = background.clone();
  cv::rectangle(empty, cv::Rect(90, 5, 25, 90), cv::Scalar(20, 200, 20), cv::FILLED);
  ASSERT_TRUE(
      acc.AddTracked(Frame(empty, background), {kCentre.x + 20, kCentre.y}, kR).ok());
  EXPECT_EQ(Count(acc.united()), robot);
}

TEST(AppearanceComposite, FramesAndChromaOfAnotherSizeAreErrors) {
  const cv::Mat background = Floor();
  AppearanceAccumulator acc;
  EXPECT_FALSE(
      acc.AddTracked(Frame(cv::Mat(50, 50, CV_8UC3, cv::Scalar::all(0)), background),
                     kCentre, kR)
          .ok());
  TrackFrame f = Frame(background, background);
  cv::resize(f.background_cb, f.background_cb, {}, 0.5, 0.5);
  EXPECT_FALSE(acc.AddTracked(f, kCentre, kR).ok());
}

}  // namespace
}  // namespace topocover
