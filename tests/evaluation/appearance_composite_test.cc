// The appearance composite gated by the track counts the robot and nothing else. The
// frames are drawn here by hand: a floor of grey 120, the robot's top a disc of grey 60.
#include "topocover/evaluation/appearance_composite.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

namespace topocover {
namespace {

constexpr double kR = 10.0;  // the robot's image radius, px
const Point2d kCentre{50.3, 40.7};

cv::Mat Floor() { return cv::Mat(100, 120, CV_8U, cv::Scalar(120)); }

// The robot's top, drawn by pixel centres, into `frame`.
void DrawRobot(cv::Mat& frame, const Point2d& c, double r, int grey) {
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 0; x < frame.cols; ++x)
      if (std::hypot(x - c.x, y - c.y) <= r)
        frame.at<uchar>(y, x) = static_cast<uchar>(grey);
}

int Count(const cv::Mat& m) { return cv::countNonZero(m); }

TEST(AppearanceComposite, TheRobotAloneIsItsTop) {
  const cv::Mat background = Floor();
  cv::Mat frame = background.clone();
  DrawRobot(frame, kCentre, kR, 60);
  AppearanceAccumulator acc;
  ASSERT_TRUE(acc.AddTracked(frame, background, kCentre, kR).ok());
  // pi r^2 = 314 px; a pixel more or less on the rim.
  EXPECT_NEAR(Count(acc.united()), std::numbers::pi * kR * kR, 12);
}

TEST(AppearanceComposite, AShadowAndAnArmTouchingTheRobotAreNotCounted) {
  const cv::Mat background = Floor();
  cv::Mat frame = background.clone();
  // A shadow offset down-right, an arm reaching in from the left edge to the robot.
  DrawRobot(frame, {kCentre.x + 6, kCentre.y + 4}, kR, 80);
  cv::rectangle(frame, cv::Rect(0, 36, 45, 8), cv::Scalar(30), cv::FILLED);
  DrawRobot(frame, kCentre, kR, 60);
  AppearanceAccumulator acc;
  ASSERT_TRUE(acc.AddTracked(frame, background, kCentre, kR).ok());
  EXPECT_NEAR(Count(acc.united()), std::numbers::pi * kR * kR, 12);
  // Nothing outside the top's disc.
  int outside = 0;
  for (int y = 0; y < frame.rows; ++y) {
    for (int x = 0; x < frame.cols; ++x) {
      if (acc.united().at<uchar>(y, x) && std::hypot(x - kCentre.x, y - kCentre.y) > kR)
        ++outside;
    }
  }
  EXPECT_EQ(outside, 0);
}

TEST(AppearanceComposite, AFloorFeatureOfTheRobotsGreyUnderItLeavesNoHole) {
  // A disc of the robot's grey on the floor, in the background, all under the robot's
  // top: there its top does not differ from the background.
  cv::Mat background = Floor();
  DrawRobot(background, {kCentre.x + 0.5, kCentre.y - 0.5}, 4, 60);
  cv::Mat frame = background.clone();
  DrawRobot(frame, kCentre, kR, 60);
  AppearanceAccumulator acc;
  ASSERT_TRUE(acc.AddTracked(frame, background, kCentre, kR).ok());
  EXPECT_NEAR(Count(acc.united()), std::numbers::pi * kR * kR, 12);
}

TEST(AppearanceComposite, AnOccluderElsewhereAndAFrameWithoutTheRobotAddNothing) {
  const cv::Mat background = Floor();
  cv::Mat frame = background.clone();
  cv::rectangle(frame, cv::Rect(90, 5, 25, 90), cv::Scalar(20), cv::FILLED);
  DrawRobot(frame, kCentre, kR, 60);
  AppearanceAccumulator acc;
  ASSERT_TRUE(acc.AddTracked(frame, background, kCentre, kR).ok());
  const int robot = Count(acc.united());
  // The robot moved on but was not found where the track says: nothing added.
  cv::Mat empty = background.clone();
  cv::rectangle(empty, cv::Rect(90, 5, 25, 90), cv::Scalar(20), cv::FILLED);
  ASSERT_TRUE(acc.AddTracked(empty, background, {kCentre.x + 20, kCentre.y}, kR).ok());
  EXPECT_EQ(Count(acc.united()), robot);
}

TEST(AppearanceComposite, AFrameOfAnotherSizeIsAnError) {
  AppearanceAccumulator acc;
  const cv::Mat background = Floor();
  EXPECT_FALSE(
      acc.AddTracked(cv::Mat(50, 50, CV_8U, cv::Scalar(0)), background, kCentre, kR)
          .ok());
}

}  // namespace
}  // namespace topocover
