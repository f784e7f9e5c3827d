#include "topocover/calibration/camera_yaml.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace topocover {
namespace {

namespace fs = std::filesystem;

TEST(CameraYaml, ReadsOpenCvsOwnFile) {
  const fs::path file = "/usr/share/doc/opencv-doc/examples/data/left_intrinsics.yml";
  if (!fs::exists(file)) GTEST_FAIL() << "opencv-doc is not installed";
  Result<CameraIntrinsics> c = ReadCameraYaml(file.string());
  ASSERT_TRUE(c.ok()) << c.error().ToString();
  EXPECT_NEAR(c->fx, 535.9, 0.1);
  EXPECT_NEAR(c->fy, 535.9, 0.1);
  EXPECT_NEAR(c->cx, 342.3, 0.1);
  EXPECT_NEAR(c->cy, 235.6, 0.1);
  EXPECT_EQ(c->width, 640);
  EXPECT_EQ(c->height, 480);
  EXPECT_NEAR(c->distortion[0], -0.2664, 1e-4);
}

TEST(CameraYaml, WriteThenReadIsExact) {
  CameraIntrinsics c;
  c.fx = 501.25;
  c.fy = 499.5;
  c.cx = 321.125;
  c.cy = 239.75;
  c.distortion = {-0.3, 0.12, 0.001, -0.002, -0.03};
  c.width = 640;
  c.height = 480;
  const fs::path file = fs::temp_directory_path() / "topocover_camera_test.yml";
  ASSERT_TRUE(WriteCameraYaml(file.string(), c, {0.4, {0.3, 0.5}, {}}).ok());
  Result<CameraIntrinsics> back = ReadCameraYaml(file.string());
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_DOUBLE_EQ(back->fx, c.fx);
  EXPECT_DOUBLE_EQ(back->cy, c.cy);
  EXPECT_EQ(back->distortion, c.distortion);
  EXPECT_EQ(back->width, 640);
}

TEST(CameraYaml, MissingKeysAreNamed) {
  const fs::path file = fs::temp_directory_path() / "topocover_camera_bad.yml";
  {
    std::ofstream out(file);
    out << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n";
  }
  Result<CameraIntrinsics> c = ReadCameraYaml(file.string());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("camera_matrix"), std::string::npos);
  EXPECT_EQ(c.error().source, file.string());
  EXPECT_FALSE(ReadCameraYaml("/nonexistent.yml").ok());
  {
    std::ofstream out(file);
    out << "this is: [not: opencv yaml\n";
  }
  EXPECT_FALSE(ReadCameraYaml(file.string()).ok());
}

TEST(CameraYaml, ValuesThatCannotBeACameraAreErrorsNamingTheKey) {
  const fs::path file = fs::temp_directory_path() / "topocover_camera_hostile.yml";
  auto read = [&](const std::string& width, const std::string& k, const std::string& d) {
    {
      std::ofstream out(file);
      out << "%YAML:1.0\n---\nimage_width: " << width
          << "\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: "
             "3\n   dt: d\n   data: [ "
          << k
          << " ]\ndistortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   "
             "dt: f\n   data: [ "
          << d << " ]\n";
    }
    return ReadCameraYaml(file.string());
  };
  const std::string k = "800., 0., 320., 0., 800., 240., 0., 0., 1.",
                    d = "0., 0., 0., 0., 0.";
  ASSERT_TRUE(read("640", k, d).ok());
  struct Case {
    std::string width, k, d, key;
  };
  for (const Case& c : std::vector<Case>{
           {"-1", k, d, "image_width"},
           {"1e12", k, d, "image_width"},
           {"640", ".nan, 0., 320., 0., 800., 240., 0., 0., 1.", d, "camera_matrix"},
           {"640", "0., 0., 320., 0., 800., 240., 0., 0., 1.", d, "camera_matrix"},
           {"640", k, "0., .inf, 0., 0., 0.", "distortion_coefficients"}}) {
    Result<CameraIntrinsics> r = read(c.width, c.k, c.d);
    ASSERT_FALSE(r.ok()) << c.key;
    EXPECT_NE(r.error().message.find(c.key), std::string::npos) << r.error().message;
    EXPECT_EQ(r.error().source, file.string());
  }
}

TEST(CameraModel, UndistortInvertsProjectUnderStrongBarrelDistortion) {
  CameraIntrinsics c;
  c.fx = c.fy = 400;
  c.cx = 320;
  c.cy = 240;
  c.distortion = {-0.45, 0.2, 0.001, 0.001, -0.04};
  for (double x = -0.6; x <= 0.6; x += 0.2) {
    for (double y = -0.45; y <= 0.45; y += 0.15) {
      const Point2d px = Project(c, {x, y, 1.0});
      const Point2d back = Undistort(c, px);
      EXPECT_NEAR(back.x, x, 1e-9);
      EXPECT_NEAR(back.y, y, 1e-9);
    }
  }
}

}  // namespace
}  // namespace topocover
