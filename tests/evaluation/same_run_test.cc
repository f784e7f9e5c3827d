#include "topocover/evaluation/same_run.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace topocover {
namespace {

// A 200 x 100 px raster at 2 mm per pixel with one filled rectangle.
cv::Mat Rect(int x, int y, int w, int h) {
  cv::Mat m = cv::Mat::zeros(100, 200, CV_8U);
  cv::rectangle(m, cv::Rect(x, y, w, h), 255, cv::FILLED);
  return m;
}

TEST(CheckSameRunComposite, ASweepOnItsOwnCompositeAgreesWholly) {
  const Result<CompositeAgreement> a = CheckSameRunComposite(
      Rect(10, 10, 80, 40), Rect(10, 10, 80, 40), 2.0, "log", "img");
  ASSERT_TRUE(a) << a.error().ToString();
  EXPECT_EQ(a->sweep_on_composite, 1.0);
  EXPECT_EQ(a->composite_on_sweep, 1.0);
}

TEST(CheckSameRunComposite, OdometryDriftWithinTheToleranceAgrees) {
  // Shifted by 15 px = 30 mm, within the default 40 mm.
  const Result<CompositeAgreement> a = CheckSameRunComposite(
      Rect(25, 10, 80, 40), Rect(10, 10, 80, 40), 2.0, "log", "img");
  ASSERT_TRUE(a) << a.error().ToString();
  EXPECT_EQ(a->sweep_on_composite, 1.0);
  EXPECT_EQ(a->composite_on_sweep, 1.0);
}

TEST(CheckSameRunComposite, HalfTheRunIsAnotherRun) {
  // The log's sweep is the left half of the composite's cover: all of it lies on the
  // cover, but of the cover only the left half and a 20 px (40 mm) band are near it:
  // (40 + 20) / 80 of its columns.
  SameRunOptions o;
  const Result<CompositeAgreement> a = CheckSameRunComposite(
      Rect(10, 10, 40, 40), Rect(10, 10, 80, 40), 2.0, "trial.jsonl", "composite.png", o);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().ToString().find("trial.jsonl"), std::string::npos);
  EXPECT_NE(a.error().ToString().find("composite.png"), std::string::npos);
  EXPECT_NE(a.error().ToString().find("100% of the log's sweep"), std::string::npos)
      << a.error().ToString();
  EXPECT_NE(a.error().ToString().find("75% of that"), std::string::npos)
      << a.error().ToString();
  // Agreement asked of 70% only: the same masks agree, with those fractions.
  o.min_composite_agreement = 0.7;
  const Result<CompositeAgreement> b = CheckSameRunComposite(
      Rect(10, 10, 40, 40), Rect(10, 10, 80, 40), 2.0, "log", "img", o);
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->sweep_on_composite, 1.0);
  EXPECT_DOUBLE_EQ(b->composite_on_sweep, 60.0 / 80.0);
}

TEST(CheckSameRunComposite, FloorsApartDisagree) {
  const Result<CompositeAgreement> a = CheckSameRunComposite(
      Rect(10, 10, 40, 40), Rect(120, 40, 60, 50), 2.0, "log", "img");
  EXPECT_FALSE(a);
}

TEST(CheckSameRunComposite, MasksOfAnotherSizeOrBadTolerancesAreErrors) {
  EXPECT_FALSE(CheckSameRunComposite(cv::Mat::zeros(10, 10, CV_8U), Rect(0, 0, 5, 5), 2.0,
                                     "log", "img"));
  SameRunOptions o;
  o.min_composite_agreement = 1.5;
  EXPECT_FALSE(
      CheckSameRunComposite(Rect(0, 0, 5, 5), Rect(0, 0, 5, 5), 2.0, "log", "img", o));
}

}  // namespace
}  // namespace topocover
