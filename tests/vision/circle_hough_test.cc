#include "topocover/vision/circle_hough.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

namespace topocover {
namespace {

// A drawing 8 times finer than 320 x 240, averaged down, with Gaussian noise.
cv::Mat DownWithNoise(const cv::Mat& big, double noise_sigma, std::uint64_t seed) {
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

// A dark anti-aliased disc on a light floor, drawn 8 times finer and averaged.
cv::Mat Disc(double cx, double cy, double r, double noise_sigma, std::uint64_t seed) {
  const int s = 8;
  cv::Mat big(240 * s, 320 * s, CV_8UC1, cv::Scalar(200));
  cv::circle(big,
             cv::Point(cvRound(cx * s + (s - 1) / 2.0), cvRound(cy * s + (s - 1) / 2.0)),
             cvRound(r * s), cv::Scalar(50), cv::FILLED, cv::LINE_8);
  return DownWithNoise(big, noise_sigma, seed);
}

// A tall robot seen from above, drawn 8 times finer and averaged: its side (the
// hull of its base's circle, radius rb at (cx, cy) + offset, and its top's) in a
// mid grey, its top (radius r at (cx, cy)) darker, on a light floor.
cv::Mat TallRobot(double cx, double cy, double r, const cv::Point2d& offset, double rb,
                  double noise_sigma, std::uint64_t seed) {
  const int s = 8;
  cv::Mat big(240 * s, 320 * s, CV_8UC1, cv::Scalar(190));
  auto ring = [&](double x, double y, double radius) {
    std::vector<cv::Point> pts;
    for (int k = 0; k < 720; ++k) {
      const double a = 2 * std::numbers::pi * k / 720;
      pts.emplace_back(cvRound((x + radius * std::cos(a)) * s + (s - 1) / 2.0),
                       cvRound((y + radius * std::sin(a)) * s + (s - 1) / 2.0));
    }
    return pts;
  };
  std::vector<cv::Point> both = ring(cx + offset.x, cy + offset.y, rb), hull;
  const std::vector<cv::Point> top = ring(cx, cy, r);
  both.insert(both.end(), top.begin(), top.end());
  cv::convexHull(both, hull);
  cv::fillConvexPoly(big, hull, cv::Scalar(70), cv::LINE_8);
  cv::fillConvexPoly(big, top, cv::Scalar(45), cv::LINE_8);
  return DownWithNoise(big, noise_sigma, seed);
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

TEST(CircleHough, FindsATallRobotsTopFromItsTopAndBase) {
  // Its top's far half and its base's near half, at parallax offsets of 1 to 5 px
  // (a 30 mm robot 100 to 450 mm from the nadir of a camera 2.4 m up) in directions
  // all round: the top's centre within 0.1 px RMS. Where the top's edge over the side
  // lies within 2.5 px of the base's, the two blend (the gradient's 3 x 3 support)
  // and the base's edge is found up to 0.07 px towards the top's centre, moving the
  // centre that much away from the base. A circle fitted to the whole silhouette is
  // off by a quarter of the offset or more, when it is found at all.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(80, 160), angle(0, 2 * std::numbers::pi);
  for (double shift : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0}) {
    double se = 0, along = 0, plain_along = 0;
    int plain_found = 0;
    const int n = 24;
    for (int k = 0; k < n; ++k) {
      const double x = pos(rng) + 40, y = pos(rng), a = angle(rng);
      const cv::Point2d offset(shift * std::cos(a), shift * std::sin(a));
      const cv::Mat image = TallRobot(x, y, 13.5, offset, 13.2, 2.0, k);
      CircleHoughOptions o;
      o.radius_px = 13.5;
      const auto plain = DetectCircle(image, o);
      o.base_offset_px = {offset.x, offset.y};
      o.base_radius_px = 13.2;
      const auto d = DetectCircle(image, o);
      ASSERT_TRUE(d.has_value()) << "offset " << shift;
      EXPECT_GE(d->confidence, 0.85) << "offset " << shift;
      const double ex = d->centre_px.x - x, ey = d->centre_px.y - y;
      se += ex * ex + ey * ey;
      along += (ex * offset.x + ey * offset.y) / shift;
      if (plain) {
        ++plain_found;
        plain_along +=
            ((plain->centre_px.x - x) * offset.x + (plain->centre_px.y - y) * offset.y) /
            shift;
      }
    }
    std::printf(
        "offset %.1f px: RMS %.3f px, along it %+.3f px; a circle's %+.3f px (%d "
        "found)\n",
        shift, std::sqrt(se / n), along / n, plain_along / std::max(1, plain_found),
        plain_found);
    EXPECT_LT(std::sqrt(se / n), 0.1) << "offset " << shift;
    EXPECT_LT(std::abs(along / n), 0.08) << "offset " << shift;
    if (plain_found > 0) {
      EXPECT_GT(plain_along / plain_found, 0.25 * shift) << "offset " << shift;
    }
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
