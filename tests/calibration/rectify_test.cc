#include "topocover/calibration/rectify.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

namespace topocover {
namespace {

TEST(Rectify, FloorAndOutputPixelsMapBothWays) {
  RectifyOptions o;
  o.mm_per_px = 2;
  o.min_mm = {-100, -50};
  o.max_mm = {100, 50};
  const Point2d px = FloorToRectified(o, {10, 20});
  const Point2d back = RectifiedToFloor(o, px);
  EXPECT_NEAR(back.x, 10, 1e-12);
  EXPECT_NEAR(back.y, 20, 1e-12);
  EXPECT_NEAR(px.x, 54.5, 1e-12);
  EXPECT_NEAR(px.y, 14.5, 1e-12);
}

TEST(Rectify, TheArenaBecomesAMetricImage) {
  const std::filesystem::path arena =
      std::filesystem::path(TOPOCOVER_DATASETS_DIR) / "overhead-arena";
  Result<std::vector<FloorCorrespondence>> pts =
      LoadFloorPoints((arena / "calibrationPoints.xml").string());
  ASSERT_TRUE(pts.ok());
  Result<FloorSummary> floor = CalibrateFloor(*pts, FloorOptions{}, nullptr, false);
  ASSERT_TRUE(floor.ok());
  const cv::Mat frame = cv::imread((arena / "calibration.png").string());
  ASSERT_FALSE(frame.empty());
  RectifyOptions o;
  o.mm_per_px = 2;
  o.min_mm = {-480, -480};
  o.max_mm = {480, 480};
  Result<cv::Mat> out = RectifyFrame(frame, floor->calibration, o);
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  EXPECT_EQ(out->cols, 480);
  EXPECT_EQ(out->rows, 480);
  // Every calibration dot is dark in the rectified image where its floor
  // coordinates say it is.
  cv::Mat grey;
  cv::cvtColor(*out, grey, cv::COLOR_BGR2GRAY);
  int dark = 0;
  for (const FloorCorrespondence& p : *pts) {
    const Point2d px = FloorToRectified(o, p.floor_mm);
    dark += grey.at<uchar>(cvRound(px.y), cvRound(px.x)) < 100;
  }
  EXPECT_GE(dark, 66);  // of 69 (a few dots are small on the rim)
  cv::imwrite(
      (std::filesystem::temp_directory_path() / "topocover_rectified_arena.png").string(),
      *out);
  // A frame of another size is refused, naming both sizes.
  Result<cv::Mat> wrong = RectifyFrame(cv::Mat(100, 100, CV_8UC3), floor->calibration, o);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message.find("100 x 100"), std::string::npos);
}

}  // namespace
}  // namespace topocover
