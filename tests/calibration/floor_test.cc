// The floor calibration: on the real overhead arena (SwisTrack's 69 points, strong
// barrel distortion) against a single-view OpenCV fit of the same points, and on
// synthetic views.
#include "topocover/calibration/floor.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

namespace topocover {
namespace {

namespace fs = std::filesystem;

const fs::path kArena = fs::path(TOPOCOVER_DATASETS_DIR) / "overhead-arena";

std::vector<FloorCorrespondence> ArenaPoints() {
  Result<std::vector<FloorCorrespondence>> p =
      LoadFloorPoints((kArena / "calibrationPoints.xml").string());
  EXPECT_TRUE(p.ok()) << p.error().ToString();
  return p ? *p : std::vector<FloorCorrespondence>{};
}

// OpenCV's single-view calibration of planar points (one radial term or two), and
// the floor errors its result gives, mapped back the same way as ours.
struct OpenCvFloor {
  cv::Mat k, d, r, t;
};

OpenCvFloor OpenCvFit(const std::vector<FloorCorrespondence>& pts, int radial_terms) {
  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> image;
  for (const auto& p : pts) {
    object.emplace_back(p.floor_mm.x, p.floor_mm.y, 0.f);
    image.emplace_back(p.pixel.x, p.pixel.y);
  }
  OpenCvFloor f;
  f.k = cv::Mat::eye(3, 3, CV_64F);
  std::vector<cv::Mat> rs, ts;
  int flags = cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
  if (radial_terms == 1) flags |= cv::CALIB_FIX_K2;
  cv::calibrateCamera(std::vector<std::vector<cv::Point3f>>{object},
                      std::vector<std::vector<cv::Point2f>>{image}, cv::Size(640, 480),
                      f.k, f.d, rs, ts, flags);
  f.r = rs[0];
  f.t = ts[0];
  return f;
}

double OpenCvFloorError(const OpenCvFloor& f, const FloorCorrespondence& p) {
  FloorCalibration c;
  c.camera.fx = f.k.at<double>(0, 0);
  c.camera.fy = f.k.at<double>(1, 1);
  c.camera.cx = f.k.at<double>(0, 2);
  c.camera.cy = f.k.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) c.camera.distortion[i] = f.d.at<double>(i);
  for (int i = 0; i < 3; ++i) {
    c.rotation[i] = f.r.at<double>(i);
    c.translation[i] = f.t.at<double>(i);
  }
  const auto back = ImageToFloor(c, p.pixel);
  return back ? Distance(*back, p.floor_mm) : 1e9;
}

TEST(FloorCalibration, LoadsSwisTracksSixtyNinePoints) {
  const auto pts = ArenaPoints();
  ASSERT_EQ(pts.size(), 69u);
  EXPECT_DOUBLE_EQ(pts[0].floor_mm.x, 0.0);
  EXPECT_DOUBLE_EQ(pts[0].pixel.x, 321.7304);
  EXPECT_DOUBLE_EQ(pts[1].floor_mm.x, 101.5);
}

class ArenaTest : public ::testing::TestWithParam<int> {};

TEST_P(ArenaTest, NoWorseThanASingleViewOpenCvFitInFloorMillimetres) {
  const int radial = GetParam();
  const auto pts = ArenaPoints();
  FloorOptions o;
  o.radial_terms = radial;
  Result<FloorSummary> ours = CalibrateFloor(pts, o);
  ASSERT_TRUE(ours.ok()) << ours.error().ToString();
  const OpenCvFloor cv_fit = OpenCvFit(pts, radial);
  double cv_mean = 0, cv_max = 0, cv_loo = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const double e = OpenCvFloorError(cv_fit, pts[k]);
    cv_mean += e / pts.size();
    cv_max = std::max(cv_max, e);
    std::vector<FloorCorrespondence> rest = pts;
    rest.erase(rest.begin() + static_cast<long>(k));
    cv_loo += OpenCvFloorError(OpenCvFit(rest, radial), pts[k]) / pts.size();
  }
  std::printf(
      "radial %d: ours mean %.3f max %.3f loo %.3f mm (rms %.3f px); "
      "opencv mean %.3f max %.3f loo %.3f mm\n",
      radial, ours->mean_error_mm, ours->max_error_mm, ours->loo_mean_error_mm,
      ours->rms_px, cv_mean, cv_max, cv_loo);
  EXPECT_LE(ours->mean_error_mm, cv_mean * 1.001 + 1e-6);
  EXPECT_LE(ours->loo_mean_error_mm, cv_loo * 1.001 + 1e-6);
  EXPECT_LT(ours->mean_error_mm, 2.0);  // on a 880 mm arena
}

INSTANTIATE_TEST_SUITE_P(OneAndTwoRadialTerms, ArenaTest, ::testing::Values(1, 2));

FloorCalibration KnownCamera() {
  FloorCalibration f;
  f.model = FloorModel::kPose;
  f.camera.fx = f.camera.fy = 700;
  f.camera.cx = 322;
  f.camera.cy = 238;
  f.camera.distortion = {-0.3, 0.1, 0, 0, 0};
  f.camera.width = 640;
  f.camera.height = 480;
  f.rotation = {3.1, 0.05, -0.02};  // looking down
  f.translation = {-20, 15, 1500};
  return f;
}

std::vector<FloorCorrespondence> SyntheticPoints(const FloorCalibration& truth,
                                                 double noise_px, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, noise_px);
  std::vector<FloorCorrespondence> pts;
  for (double x = -400; x <= 400; x += 100) {
    for (double y = -300; y <= 300; y += 100) {
      Point2d px = FloorToImage(truth, {x, y});
      px.x += n(*rng);
      px.y += n(*rng);
      pts.push_back({{x, y}, px});
    }
  }
  return pts;
}

TEST(FloorCalibration, MapsBothWaysConsistently) {
  const FloorCalibration f = KnownCamera();
  for (double x = -500; x <= 500; x += 125) {
    for (double y = -350; y <= 350; y += 175) {
      const auto back = ImageToFloor(f, FloorToImage(f, {x, y}));
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(back->x, x, 1e-6);
      EXPECT_NEAR(back->y, y, 1e-6);
    }
  }
}

// A point `height` towards the camera from floor point p lies on the ray from the
// camera's centre C (OpenCV's Rodrigues, -R^T t) to the floor point p' that similar
// triangles give: p' = C + (P - C) C_z / (C_z - P_z).
Point2d FloorPointBehind(const FloorCalibration& f, const Point2d& p, double height) {
  cv::Mat r;
  cv::Rodrigues(cv::Vec3d(f.rotation[0], f.rotation[1], f.rotation[2]), r);
  const cv::Mat c =
      -r.t() * cv::Mat(cv::Vec3d(f.translation[0], f.translation[1], f.translation[2]));
  const double cx = c.at<double>(0), cy = c.at<double>(1), cz = c.at<double>(2);
  const double pz = cz > 0 ? height : -height;  // towards the camera
  const double k = cz / (cz - pz);
  return {cx + (p.x - cx) * k, cy + (p.y - cy) * k};
}

TEST(FloorCalibration, HeightsAreTowardsTheCameraOnEitherSideOfTheFloorFrame) {
  // The synthetic camera lies on the floor frame's +z side; the overhead arena's
  // fit (its floor frame's x and y seen as the image's) on its -z side.
  Result<FloorSummary> arena =
      CalibrateFloor(ArenaPoints(), FloorOptions{}, nullptr, false);
  ASSERT_TRUE(arena.ok());
  const FloorCalibration cameras[] = {KnownCamera(), arena->calibration};
  EXPECT_EQ(CameraSide(cameras[0]), 1.0);
  EXPECT_EQ(CameraSide(cameras[1]), -1.0);
  EXPECT_NEAR(CameraHeightMm(cameras[0]), 1500, 40);
  for (const FloorCalibration& f : cameras) {
    for (const Point2d p : {Point2d{0, 0}, Point2d{300, -200}, Point2d{-350, 250}}) {
      const Point2d top = FloorToImage(f, p, 30.0);
      const Point2d seen = FloorToImage(f, FloorPointBehind(f, p, 30.0));
      EXPECT_NEAR(top.x, seen.x, 1e-6);
      EXPECT_NEAR(top.y, seen.y, 1e-6);
      const auto under = ImageToFloor(f, top, 30.0);
      ASSERT_TRUE(under.has_value());
      EXPECT_NEAR(under->x, p.x, 1e-6);
      EXPECT_NEAR(under->y, p.y, 1e-6);
      // Nearer the camera, a span looks longer.
      const double on_floor =
          Distance(FloorToImage(f, p), FloorToImage(f, {p.x + 50, p.y}));
      const double up = Distance(top, FloorToImage(f, {p.x + 50, p.y}, 30.0));
      EXPECT_GT(up, on_floor * 1.005);
    }
  }
}

TEST(FloorCalibration, PoseModelRecoversThePoseWithKnownIntrinsics) {
  const FloorCalibration truth = KnownCamera();
  std::mt19937 rng(5);
  const auto pts = SyntheticPoints(truth, 0.2, &rng);
  FloorOptions o;
  o.model = FloorModel::kPose;
  Result<FloorSummary> s = CalibrateFloor(pts, o, &truth.camera);
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(s->calibration.translation[i], truth.translation[i], 3.0);
  // The error is the pixel noise seen on the floor: 0.2 px at 1500 / 700 mm per px,
  // about 0.43 mm per axis, 0.54 mm in the mean of the norm.
  EXPECT_LT(s->mean_error_mm, 0.7);
  // The propagated uncertainty of a mapped point is small and positive.
  const auto cov = FloorPointCovariance(s->calibration, {320, 240});
  EXPECT_GT(cov[0], 0.0);
  EXPECT_LT(std::sqrt(cov[0]), 1.0);
}

TEST(FloorCalibration, PropagatedUncertaintyMatchesTheSpread) {
  const FloorCalibration truth = KnownCamera();
  const Point2d probe{500, 400};  // far from the centre, where it matters
  std::mt19937 rng(11);
  std::vector<double> xs;
  double sigma = 0;
  const int trials = 40;
  FloorOptions o;
  o.model = FloorModel::kPose;
  for (int t = 0; t < trials; ++t) {
    Result<FloorSummary> s =
        CalibrateFloor(SyntheticPoints(truth, 0.5, &rng), o, &truth.camera, false);
    ASSERT_TRUE(s.ok());
    xs.push_back(ImageToFloor(s->calibration, probe)->x);
    sigma += std::sqrt(FloorPointCovariance(s->calibration, probe)[0]) / trials;
  }
  double m = 0, q = 0;
  for (double x : xs) m += x / trials;
  for (double x : xs) q += (x - m) * (x - m) / (trials - 1);
  const double spread = std::sqrt(q);
  EXPECT_GT(sigma, spread / 1.5);
  EXPECT_LT(sigma, spread * 1.5);
}

TEST(FloorCalibration, BadPointSetsAreErrors) {
  std::vector<FloorCorrespondence> three = {
      {{0, 0}, {1, 1}}, {{1, 0}, {2, 1}}, {{0, 1}, {1, 2}}};
  Result<FloorSummary> a = CalibrateFloor(three, FloorOptions{});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("at least 4"), std::string::npos);
  std::vector<FloorCorrespondence> line;
  for (int k = 0; k < 8; ++k)
    line.push_back({{k * 10.0, k * 5.0}, {100.0 + k, 50.0 + k}});
  Result<FloorSummary> b = CalibrateFloor(line, FloorOptions{});
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("collinear"), std::string::npos);
  FloorOptions pose;
  pose.model = FloorModel::kPose;
  EXPECT_FALSE(CalibrateFloor(ArenaPoints(), pose).ok());  // no intrinsics given
}

TEST(FloorCalibration, TooFewPointsForTheModelsParametersAreAnError) {
  // Each point gives two equations; a fit needs two more than it has parameters.
  const std::vector<FloorCorrespondence> all = ArenaPoints();
  const std::vector<FloorCorrespondence> six(all.begin(), all.begin() + 6);
  Result<FloorSummary> full = CalibrateFloor(six, FloorOptions{});
  ASSERT_FALSE(full.ok());
  EXPECT_NE(full.error().message.find("11 parameters"), std::string::npos)
      << full.error().message;
  EXPECT_NE(full.error().message.find("at least 7"), std::string::npos);
  const std::vector<FloorCorrespondence> seven(all.begin(), all.begin() + 7);
  EXPECT_TRUE(CalibrateFloor(seven, FloorOptions{}).ok());
  FloorOptions small;  // 8 parameters: f, k1 and the pose
  small.radial_terms = 1;
  small.fix_principal_point = true;
  EXPECT_EQ(FloorFreeParameters(small), 8);
  const std::vector<FloorCorrespondence> four(all.begin(), all.begin() + 4),
      five(all.begin(), all.begin() + 5);
  EXPECT_FALSE(CalibrateFloor(four, small).ok());
  EXPECT_TRUE(CalibrateFloor(five, small).ok());
}

TEST(FloorCalibration, APointFarOffIsRefusedAndNamed) {
  std::vector<FloorCorrespondence> pts = ArenaPoints();
  pts[11].pixel.x += 99999;
  Result<FloorSummary> s = CalibrateFloor(pts, FloorOptions{});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().option, "max_rms_px");
  EXPECT_NE(s.error().message.find("point 12 "), std::string::npos) << s.error().message;
}

TEST(FloorCalibration, LeaveOneOutEqualsAFitWithoutEachPoint) {
  // The definition, computed here fit by fit from OpenCV's start, against the
  // calibration's warm-started leave-one-out fits.
  const std::vector<FloorCorrespondence> all = ArenaPoints();
  const std::vector<FloorCorrespondence> pts(all.begin(), all.begin() + 30);
  Result<FloorSummary> s = CalibrateFloor(pts, FloorOptions{});
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  double truth = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    std::vector<FloorCorrespondence> rest = pts;
    rest.erase(rest.begin() + static_cast<long>(k));
    Result<FloorSummary> f = CalibrateFloor(rest, FloorOptions{}, nullptr, false);
    ASSERT_TRUE(f.ok());
    truth += Distance(*ImageToFloor(f->calibration, pts[k].pixel), pts[k].floor_mm) /
             pts.size();
  }
  std::printf("leave-one-out mean error %.5f mm, fit by fit %.5f mm\n",
              s->loo_mean_error_mm, truth);
  EXPECT_NEAR(s->loo_mean_error_mm, truth, 0.01 * truth);
}

TEST(FloorCalibration, FileErrorsNameTheFileAndLine) {
  const fs::path csv = fs::temp_directory_path() / "topocover_floor_bad.csv";
  {
    std::ofstream out(csv);
    out << "x_mm,y_mm,u_px,v_px\n0,0,320,240\n100,0,abc,240\n";
  }
  Result<std::vector<FloorCorrespondence>> r = LoadFloorPoints(csv.string());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, 3);
  EXPECT_EQ(r.error().source, csv.string());
  const fs::path xml = fs::temp_directory_path() / "topocover_floor_bad.xml";
  {
    std::ofstream out(xml);
    out << "<pointlist><points><point><xworld>1</xworld><yworld>2</yworld><ximage>3</"
           "ximage>"
           "</point></points></pointlist>";
  }
  Result<std::vector<FloorCorrespondence>> x = LoadFloorPoints(xml.string());
  ASSERT_FALSE(x.ok());
  EXPECT_NE(x.error().message.find("yimage"), std::string::npos);
  EXPECT_FALSE(LoadFloorPoints("/nonexistent.xml").ok());
}

TEST(FloorCalibration, YamlRoundTrip) {
  Result<FloorSummary> s = CalibrateFloor(ArenaPoints(), FloorOptions{}, nullptr, false);
  ASSERT_TRUE(s.ok());
  const fs::path file = fs::temp_directory_path() / "topocover_floor.yml";
  ASSERT_TRUE(WriteFloorYaml(file.string(), *s).ok());
  Result<FloorCalibration> back = ReadFloorYaml(file.string());
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  const Point2d px{400, 300};
  EXPECT_NEAR(ImageToFloor(*back, px)->x, ImageToFloor(s->calibration, px)->x, 1e-6);
  EXPECT_EQ(back->covariance.size(), s->calibration.covariance.size());
}

// A floor file as a user or another tool might write it: the keys' texts given.
struct FloorText {
  std::string model = "planar", width = "640", height = "480";
  std::string k_type = "d", k = "800., 0., 320., 0., 800., 240., 0., 0., 1.";
  std::string d = "-0.1, 0.01, 0., 0., 0.";
  std::string r_type = "d", r = "3.1, 0.05, 0.02";
  std::string t = "10., -20., 2400.";
};
std::string Write(const FloorText& f) {
  const fs::path file = fs::temp_directory_path() / "topocover_floor_hostile.yml";
  std::ofstream out(file);
  out << "%YAML:1.0\n---\nmodel: " << f.model << "\nimage_width: " << f.width
      << "\nimage_height: " << f.height
      << "\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: " << f.k_type
      << "\n   data: [ " << f.k
      << " ]\ndistortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   dt: d"
      << "\n   data: [ " << f.d
      << " ]\nrotation_vector: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: "
      << f.r_type << "\n   data: [ " << f.r
      << " ]\ntranslation_vector_mm: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d"
      << "\n   data: [ " << f.t << " ]\n";
  return file.string();
}

TEST(FloorYaml, MatricesStoredAsFloatOrIntegerAreReadAsTheirValues) {
  FloorText f;
  Result<FloorCalibration> as_double = ReadFloorYaml(Write(f));
  ASSERT_TRUE(as_double.ok()) << as_double.error().ToString();
  f.k_type = "f";
  f.r_type = "f";
  Result<FloorCalibration> as_float = ReadFloorYaml(Write(f));
  ASSERT_TRUE(as_float.ok()) << as_float.error().ToString();
  EXPECT_DOUBLE_EQ(as_float->camera.fx, 800.0);
  EXPECT_DOUBLE_EQ(as_float->camera.cy, 240.0);
  EXPECT_NEAR(as_float->rotation[0], 3.1, 1e-6);
  EXPECT_NEAR(as_float->rotation[1], 0.05, 1e-7);
  f.k_type = "i";
  f.k = "800, 0, 320, 0, 800, 240, 0, 0, 1";
  Result<FloorCalibration> as_int = ReadFloorYaml(Write(f));
  ASSERT_TRUE(as_int.ok()) << as_int.error().ToString();
  EXPECT_DOUBLE_EQ(as_int->camera.cx, 320.0);
}

TEST(FloorYaml, ValuesThatCannotBeACameraAreErrorsNamingTheKey) {
  struct Case {
    const char* what;
    FloorText text;
    const char* key;
  };
  std::vector<Case> cases;
  auto add = [&](const char* what, const char* key, auto change) {
    FloorText f;
    change(f);
    cases.push_back({what, f, key});
  };
  add("an unknown model", "model", [](FloorText& f) { f.model = "banana"; });
  add("a NaN focal length", "camera_matrix",
      [](FloorText& f) { f.k = ".nan, 0., 320., 0., 800., 240., 0., 0., 1."; });
  add("an infinite principal point", "camera_matrix",
      [](FloorText& f) { f.k = "800., 0., .inf, 0., 800., 240., 0., 0., 1."; });
  add("a zero focal length", "camera_matrix",
      [](FloorText& f) { f.k = "0., 0., 320., 0., 800., 240., 0., 0., 1."; });
  add("a huge focal length", "camera_matrix",
      [](FloorText& f) { f.k = "1e300, 0., 320., 0., 800., 240., 0., 0., 1."; });
  add("a negative width", "image_width", [](FloorText& f) { f.width = "-640"; });
  add("a huge width", "image_width", [](FloorText& f) { f.width = "2000000000"; });
  add("a fractional height", "image_height", [](FloorText& f) { f.height = "480.5"; });
  add("a NaN distortion", "distortion_coefficients",
      [](FloorText& f) { f.d = "-0.1, .nan, 0., 0., 0."; });
  add("four distortion coefficients", "distortion_coefficients",
      [](FloorText& f) { f.d = "-0.1, 0.01, 0., 0."; });
  add("an infinite rotation", "rotation_vector",
      [](FloorText& f) { f.r = ".inf, 0., 0."; });
  add("a translation of 1e300 mm", "translation_vector_mm",
      [](FloorText& f) { f.t = "0., 0., 1e300"; });
  add("a principal point far outside the image", "camera_matrix",
      [](FloorText& f) { f.k = "800., 0., 1e5, 0., 800., 240., 0., 0., 1."; });
  for (const Case& c : cases) {
    const std::string file = Write(c.text);
    Result<FloorCalibration> r = ReadFloorYaml(file);
    ASSERT_FALSE(r.ok()) << c.what;
    EXPECT_NE(r.error().message.find(c.key), std::string::npos)
        << c.what << ": " << r.error().message;
    EXPECT_EQ(r.error().source, file) << c.what;
  }
}

}  // namespace
}  // namespace topocover
