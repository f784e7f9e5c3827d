// Tracking across a cluttered floor. A video rendered through the overhead arena's
// camera over its real background (whose own objects are two red discs of about
// the robot's size), to which are added printed markings (dark tape lines and
// text), a static disc of the robot's size and grey and one darker. The robot,
// followed by a soft shadow, passes over the centre of each disc and across every
// marking while the light drifts down by 15% and flickers, and a person's arm
// reaches in over it for 3 s. Four scenes: a flat robot in a shadow, in a fainter
// one on its other side, a 30 mm tall robot, and that robot in a shadow.
#include "topocover/vision/renderer.h"
#include "topocover/vision/track_video.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace topocover {
namespace {

namespace fs = std::filesystem;

const fs::path kArena = fs::path(TOPOCOVER_DATASETS_DIR) / "overhead-arena";

// Straight runs between the waypoints at `speed` mm/s, sampled every 1/60 s, turning
// on the spot (0.5 s) at each waypoint.
std::vector<TruthPose> Through(const std::vector<Point2d>& w, double speed) {
  std::vector<TruthPose> t;
  double time = 0;
  double heading = std::atan2(w[1].y - w[0].y, w[1].x - w[0].x);
  t.push_back({0, w[0].x, w[0].y, heading});
  for (std::size_t k = 1; k < w.size(); ++k) {
    const double next = std::atan2(w[k].y - w[k - 1].y, w[k].x - w[k - 1].x);
    for (int s = 1; s <= 30; ++s) {
      time += 1.0 / 60;
      t.push_back({time, w[k - 1].x, w[k - 1].y,
                   heading + std::remainder(next - heading, 2 * M_PI) * s / 30});
    }
    heading = next;
    const double d = Distance(w[k - 1], w[k]);
    const int steps = static_cast<int>(std::ceil(d / speed * 60));
    for (int s = 1; s <= steps; ++s) {
      time += d / speed / steps;
      const double f = static_cast<double>(s) / steps;
      t.push_back({time, w[k - 1].x + f * (w[k].x - w[k - 1].x),
                   w[k - 1].y + f * (w[k].y - w[k - 1].y), heading});
    }
  }
  return t;
}

// Half as far again past `through` as it is from `from`: a run that crosses a disc
// at `through` and turns only well past it.
Point2d Past(const Point2d& from, const Point2d& through) {
  return {through.x + 0.5 * (through.x - from.x), through.y + 0.5 * (through.y - from.y)};
}

// One rendering of the cluttered floor: the robot's height, where its shadow falls
// and how dark it is, the noise's seed; and what the tracker must reach on it.
struct Scene {
  std::string name;
  double robot_height_mm = 0;
  Point2d shadow_offset_mm;
  double shadow_darkness = 0;
  std::uint64_t seed = 1;
  double min_tracked = 0.995;  // of the visible frames
  double max_rms_px = 0.2;
};

void PrintTo(const Scene& s, std::ostream* out) { *out << s.name; }

class ClutteredFloor : public ::testing::TestWithParam<Scene> {
 protected:
  void SetUp() override {
    Result<std::vector<FloorCorrespondence>> pts =
        LoadFloorPoints((kArena / "calibrationPoints.xml").string());
    ASSERT_TRUE(pts.ok());
    Result<FloorSummary> f = CalibrateFloor(*pts, FloorOptions{}, nullptr, false);
    ASSERT_TRUE(f.ok());
    floor_ = f->calibration;
    auto on_floor = [&](double u, double v) { return *ImageToFloor(floor_, {u, v}); };
    // The background's red discs, where the image shows them.
    const Point2d red_a = on_floor(379, 126), red_b = on_floor(268, 357);
    // A disc of the robot's size and grey, and a darker one, on the way between them.
    const Point2d grey{-150, 60}, dark{120, -120};
    cv::Mat background = cv::imread((kArena / "background.png").string());
    ASSERT_FALSE(background.empty());
    DrawFloorShapes(&background, floor_, {{grey, 27.5}}, {}, 45);
    DrawFloorShapes(&background, floor_, {{dark, 27.5}}, {}, 20);
    // Printed markings: three strips of dark tape and a line of text.
    DrawFloorShapes(
        &background, floor_, {},
        {{{-300, -40}, {300, -40}}, {{40, -300}, {40, 300}}, {{-300, 200}, {200, -300}}},
        35, 19.0);
    const Point2d text_at = FloorToImage(floor_, {-260, 140});
    cv::putText(background, "TRIAL 7  A-3",
                cv::Point(cvRound(text_at.x), cvRound(text_at.y)),
                cv::FONT_HERSHEY_SIMPLEX, 0.9, cv::Scalar::all(50), 2, cv::LINE_AA);
    const std::vector<TruthPose> truth = Through({{-200, 230},
                                                  red_a,
                                                  Past(red_a, grey),
                                                  {-250, -100},
                                                  Past({-250, -100}, dark),
                                                  red_b,
                                                  {260, -60}},
                                                 40);
    const Scene& scene = GetParam();
    RenderOptions o;
    o.robot_height_mm = scene.robot_height_mm;
    o.brightness_drift = 0.15;
    o.shadow_offset_mm = scene.shadow_offset_mm;
    o.shadow_darkness = scene.shadow_darkness;
    o.arm_start_s = 20;
    o.arm_s = 3;
    o.seed = scene.seed;
    video_ = (fs::temp_directory_path() / ("topocover_cluttered_" + scene.name + ".avi"))
                 .string();
    Result<RenderSummary> s = RenderVideo(truth, floor_, background, o, video_);
    ASSERT_TRUE(s.ok()) << s.error().ToString();
    ASSERT_TRUE(WriteTruthPixelsCsv(video_ + ".truth.csv", s->truth_px).ok());
  }

  FloorCalibration floor_;
  std::string video_;
};

TEST_P(ClutteredFloor, TracksAlmostEveryVisibleFrameWithinAFifthOfAPixel) {
  TrackVideoOptions o;
  o.tracker.robot_height_mm = GetParam().robot_height_mm;
  Result<TrackVideoResult> r = TrackVideo(video_, &floor_, o);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_TRUE(WritePathCsv(video_ + ".path.csv", r->points).ok());
  Result<TruthComparison> c = CompareWithTruth(r->points, video_ + ".truth.csv");
  ASSERT_TRUE(c.ok()) << c.error().ToString();
  std::printf(
      "%s: visible %lld tracked %lld (rms %.3f max %.3f px); partly visible %lld "
      "tracked %lld (max %.3f px); hidden %lld tracked %lld\n",
      GetParam().name.c_str(), c->visible, c->tracked_visible, c->rms_px, c->max_px,
      c->partly_visible, c->tracked_partly_visible, c->max_partly_visible_px, c->hidden,
      c->tracked_invisible);
  EXPECT_GE(static_cast<double>(c->tracked_visible), GetParam().min_tracked * c->visible);
  EXPECT_LE(c->rms_px, GetParam().max_rms_px);
  EXPECT_LT(c->max_px, 2.0);
  EXPECT_LT(c->max_partly_visible_px, 2.0);  // tracked under the arm's edge: placed
  EXPECT_GT(c->hidden, 0);                   // the arm hides it
  EXPECT_EQ(c->tracked_invisible, 0);        // and then it is lost, not guessed
}

// The goal (99.5% of the visible frames, 0.2 px RMS) in every scene. A tall robot is
// fitted as its top's circle on the half away from the camera's nadir and its
// base's on the half towards it: its side, seen there, joins the two.
INSTANTIATE_TEST_SUITE_P(
    Scenes, ClutteredFloor,
    ::testing::Values(Scene{"flat_robot", 0.0, {14, -10}, 0.35, 1},
                      Scene{"flat_robot_faint_shadow", 0.0, {10, 10}, 0.2, 3},
                      Scene{"tall_robot", 30.0, {0, 0}, 0.0, 2},
                      Scene{"tall_robot_in_a_shadow", 30.0, {-12, 14}, 0.35, 2}),
    [](const ::testing::TestParamInfo<Scene>& i) { return i.param.name; });

}  // namespace
}  // namespace topocover
