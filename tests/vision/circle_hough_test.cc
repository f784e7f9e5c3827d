#include "topocover/vision/circle_hough.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <random>

namespace topocover {
namespace {

// A dark anti-aliased disc on a light floor, drawn 8 times finer and averaged.
cv::Mat Disc(double cx, double cy, double r, double noise_sigma, std::uint64_t seed) {
  const int s = 8;
  cv::Mat big(240 * s, 320 * s, CV_8UC1, cv::Scalar(200));
  cv::circle(big,
             cv::Point(cvRound(cx * s + (s - 1) / 2.0), cvRound(cy * s + (s - 1) / 2.0)),
             cvRound(r * s), cv::Scalar(50), cv::FILLED, cv::LINE_8);
  cv::Mat img;
  cv::resize(big, img, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  if (noise_sigma > 0) {
    cv::Mat n(img.size(), CV_32F);
    cv::RNG(seed).fill(n, cv::RNG::NORMAL, 0, noise_sigma);
    cv::Mat f;
    img.convertTo(f, CV_32F);
    f += n;
    f.convertTo(img, CV_8U);
  }
  return img;
}

TEST(CircleHough, FindsASubPixelCentre) {
  CircleHoughOptions o;
  o.radius_px = 12;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(60, 200);
  double se = 0;
  const int n = 30;
  for (int k = 0; k < n; ++k) {
    const double x = pos(rng), y = pos(rng) * 0.8;
    const auto d = DetectCircle(Disc(x, y, 12, 2.0, k), o);
    ASSERT_TRUE(d.has_value());
    se += (d->centre_px.x - x) * (d->centre_px.x - x) +
          (d->centre_px.y - y) * (d->centre_px.y - y);
    EXPECT_NEAR(d->radius_px, 12, 0.5);
    EXPECT_GT(d->confidence, 0.9);
  }
  EXPECT_LT(std::sqrt(se / n), 0.1);  // Davies: about 0.1 px after refinement
}

TEST(CircleHough, FindsSmallCirclesWholeAsWellAsLargeOnes) {
  // A whole outline shows as whole at any size: a circle of 5 px has about 31 px of
  // edge, fewer than the 64 sectors a large one's confidence is counted over.
  for (double r : {5.0, 6.0, 8.0, 9.0, 12.0, 20.0}) {
    CircleHoughOptions o;
    o.radius_px = r;
    const double x = 150.3, y = 110.6;
    const auto d = DetectCircle(Disc(x, y, r, 1.0, 5), o);
    ASSERT_TRUE(d.has_value()) << "radius " << r;
    EXPECT_GT(d->confidence, 0.9) << "radius " << r;
    EXPECT_NEAR(d->centre_px.x, x, 0.2) << "radius " << r;
    EXPECT_NEAR(d->centre_px.y, y, 0.2) << "radius " << r;
  }
}

TEST(CircleHough, LooksOnlyInsideTheWindow) {
  CircleHoughOptions o;
  o.radius_px = 12;
  const cv::Mat img = Disc(100, 100, 12, 0, 1);
  EXPECT_TRUE(DetectCircle(img, o, cv::Rect(70, 70, 60, 60)).has_value());
  EXPECT_FALSE(DetectCircle(img, o, cv::Rect(200, 150, 60, 60)).has_value());
  const auto d = DetectCircle(img, o, cv::Rect(70, 70, 60, 60));
  EXPECT_NEAR(d->centre_px.x, 100, 0.2);  // in image coordinates, not the window's
}

TEST(CircleHough, IgnoresCirclesOfAnotherSizeAndBlankImages) {
  CircleHoughOptions o;
  o.radius_px = 12;
  EXPECT_FALSE(DetectCircle(Disc(150, 120, 35, 1.0, 2), o).has_value());
  EXPECT_FALSE(DetectCircle(cv::Mat(240, 320, CV_8UC1, cv::Scalar(128)), o).has_value());
  cv::Mat square(240, 320, CV_8UC1, cv::Scalar(200));
  cv::rectangle(square, cv::Rect(100, 80, 30, 30), cv::Scalar(50), cv::FILLED);
  EXPECT_FALSE(DetectCircle(square, o).has_value());
}

TEST(CircleHough, OptionsAreChecked) {
  CircleHoughOptions o;
  std::string why;
  o.radius_px = 1;
  EXPECT_FALSE(o.IsValid(&why));
  o.radius_px = 10;
  o.radius_tolerance_px = 10;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace topocover
