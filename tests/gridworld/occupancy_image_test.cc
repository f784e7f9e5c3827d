#include "topocover/gridworld/occupancy_image.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

namespace topocover {
namespace {

namespace fs = std::filesystem;

fs::path Temp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "topocover_occupancy_test";
  fs::create_directories(dir);
  return dir / name;
}

// A 20 x 10 pixel plan, white, with one dark pixel at column 13, row 2 from the top.
cv::Mat Plan() {
  cv::Mat m(10, 20, CV_8UC1, cv::Scalar(255));
  m.at<uchar>(2, 13) = 0;
  m.at<uchar>(9, 0) = 249;  // just below the free threshold: an obstacle
  return m;
}

TEST(OccupancyImage, ACellIsAnObstacleWhenAnyOfItsPixelsIs) {
  const fs::path png = Temp("plan.png");
  ASSERT_TRUE(cv::imwrite(png.string(), Plan()));
  OccupancyImageOptions o;
  o.resolution_m = 0.05;
  o.cell_size_m = 0.1;  // 2 x 2 pixels per cell -> 10 x 5 cells
  Result<WorldMap> map = LoadOccupancyImage(png.string(), o);
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  ASSERT_EQ(map->obstacle.width(), 10);
  ASSERT_EQ(map->obstacle.height(), 5);
  // Pixel (col 13, row 2 from top) -> cell column 6, row from bottom (9 - 2) / 2 = 3.
  EXPECT_TRUE(map->obstacle(6, 3));
  // Pixel (col 0, bottom row) value 249 -> cell (0, 0).
  EXPECT_TRUE(map->obstacle(0, 0));
  int count = 0;
  for (auto v : map->obstacle.data()) count += v;
  EXPECT_EQ(count, 2);
  EXPECT_EQ(map->source, png.string());
}

TEST(OccupancyImage, NonIntegerResamplingNeverOpensAPassage) {
  // A one-pixel vertical wall must block every cell row at 1.5 pixels per cell.
  cv::Mat m(30, 30, CV_8UC1, cv::Scalar(255));
  m.col(10).setTo(0);
  const fs::path pgm = Temp("wall.pgm");
  ASSERT_TRUE(cv::imwrite(pgm.string(), m));
  OccupancyImageOptions o;
  o.resolution_m = 0.05;
  o.cell_size_m = 0.075;
  Result<WorldMap> map = LoadOccupancyImage(pgm.string(), o);
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_EQ(map->obstacle.width(), 20);
  for (int j = 0; j < map->obstacle.height(); ++j) {
    int blocked = 0;
    for (int i = 0; i < map->obstacle.width(); ++i) blocked += map->obstacle(i, j);
    EXPECT_GE(blocked, 1) << "row " << j;
  }
}

TEST(OccupancyImage, RosMapYamlUsesItsThresholds) {
  cv::Mat m(4, 4, CV_8UC1, cv::Scalar(254));
  m.at<uchar>(0, 0) = 0;    // occupied
  m.at<uchar>(0, 3) = 205;  // unknown grey: p = 0.196 -> not free (free_thresh 0.196)
  ASSERT_TRUE(cv::imwrite(Temp("ros.pgm").string(), m));
  {
    std::ofstream y(Temp("ros.yaml"));
    y << "image: ros.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  Result<WorldMap> map = LoadRosMapYaml(Temp("ros.yaml").string(), 0.05);
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_TRUE(map->obstacle(0, 3));
  EXPECT_TRUE(map->obstacle(3, 3));
  EXPECT_FALSE(map->obstacle(1, 1));
}

TEST(OccupancyImage, RosMapYamlErrorsNameTheFile) {
  {
    std::ofstream y(Temp("missing_key.yaml"));
    y << "image: ros.pgm\nresolution: 0.05\n";
  }
  Result<WorldMap> a = LoadRosMapYaml(Temp("missing_key.yaml").string());
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("occupied_thresh"), std::string::npos);
  {
    std::ofstream y(Temp("broken.yaml"));
    y << "image: [unclosed\n";
  }
  Result<WorldMap> b = LoadRosMapYaml(Temp("broken.yaml").string());
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().source, Temp("broken.yaml").string());
  EXPECT_FALSE(LoadRosMapYaml("/nonexistent.yaml").ok());
}

TEST(OccupancyImage, RosMapYamlResolutionsOutOfRangeAreErrors) {
  cv::Mat m(4, 4, CV_8UC1, cv::Scalar(254));
  ASSERT_TRUE(cv::imwrite(Temp("ros_range.pgm").string(), m));
  auto load = [&](const std::string& resolution) {
    std::ofstream(Temp("ros_range.yaml"))
        << "image: ros_range.pgm\nresolution: " << resolution
        << "\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    return LoadRosMapYaml(Temp("ros_range.yaml").string(), 0.05);
  };
  // 1e300 m per pixel: 4 pixels make a plan of 8e301 cells a side, refused with its
  // size (the message once converted that to an integer, undefined behaviour).
  Result<WorldMap> huge = load("1e300");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message.find("8e+301 x 8e+301 cells"), std::string::npos)
      << huge.error().message;
  for (const char* bad : {".inf", ".nan", "-0.05", "0"}) {
    Result<WorldMap> r = load(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find("resolution"), std::string::npos) << bad;
  }
  // 1e-300 m per pixel: the whole image a speck of one cell, a plan without cells
  // (it was returned as a world of 0 x 0 cells).
  Result<WorldMap> tiny = load("1e-300");
  ASSERT_FALSE(tiny.ok());
  EXPECT_NE(tiny.error().message.find("0 x 0 cells"), std::string::npos)
      << tiny.error().message;
}

TEST(OccupancyImage, UnreadableImagesAreErrorsNotCrashes) {
  EXPECT_FALSE(LoadOccupancyImage("/nonexistent/plan.png").ok());
  {
    std::ofstream f(Temp("garbage.png"));
    f << "this is not a png";
  }
  Result<WorldMap> r = LoadOccupancyImage(Temp("garbage.png").string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("cannot decode"), std::string::npos);
  OccupancyImageOptions bad;
  bad.resolution_m = 0;
  EXPECT_FALSE(LoadOccupancyImage(Temp("plan.png").string(), bad).ok());
}

TEST(OccupancyImage, RealFloorPlansLoadAtThirtyCentimetreCells) {
  const fs::path dir = fs::path(TOPOCOVER_DATASETS_DIR) / "floorplans";
  OccupancyImageOptions o;
  o.cell_size_m = 0.3;
  for (const char* name : {"lab_ipa.png", "Freiburg52_scan.png", "lab_c_scan.png",
                           "office_a_furnitures.png"}) {
    Result<WorldMap> map = LoadOccupancyImage((dir / name).string(), o);
    ASSERT_TRUE(map.ok()) << map.error().ToString();
    EXPECT_GT(map->obstacle.width(), 100) << name;
    int free = 0;
    for (auto v : map->obstacle.data()) free += v == 0;
    EXPECT_GT(free, 1000) << name;
  }
}

}  // namespace
}  // namespace topocover
