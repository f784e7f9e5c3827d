// Tracking on videos rendered at test time through the real overhead-arena camera
// (its floor calibration fitted from the 69 points), over its real background with
// its two round red distractors, with noise, blur, flicker and a 2-second occlusion.
#include "topocover/vision/track_video.h"

#include "topocover/vision/renderer.h"
#include "topocover/vision/video_reader.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace topocover {
namespace {

namespace fs = std::filesystem;

const fs::path kArena = fs::path(TOPOCOVER_DATASETS_DIR) / "overhead-arena";

// A zigzag at 40 mm/s over the arena, 26 s; its first strip crosses a distractor.
std::vector<TruthPose> Zigzag() {
  std::vector<TruthPose> t;
  double time = 0, x = -250, y = -250;
  int dir = 1;
  const double dt = 1.0 / 30;
  t.push_back({0, x, y, std::numbers::pi / 2});
  for (int strip = 0; strip < 2; ++strip) {
    const double y1 = dir > 0 ? 250 : -250;
    while ((dir > 0 && y < y1) || (dir < 0 && y > y1)) {
      y += dir * 40 * dt;
      time += dt;
      t.push_back({time, x, y, dir > 0 ? std::numbers::pi / 2 : -std::numbers::pi / 2});
    }
    for (int k = 0; k < 60; ++k) {
      x += 80.0 / 60;
      time += dt;
      t.push_back({time, x, y, 0});
    }
    dir = -dir;
  }
  return t;
}

class RenderedArena : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Result<std::vector<FloorCorrespondence>> pts =
        LoadFloorPoints((kArena / "calibrationPoints.xml").string());
    ASSERT_TRUE(pts.ok());
    Result<FloorSummary> f = CalibrateFloor(*pts, FloorOptions{}, nullptr, false);
    ASSERT_TRUE(f.ok());
    floor_ = new FloorCalibration(f->calibration);
    truth_ = new std::vector<TruthPose>(Zigzag());
    RenderOptions o;
    o.occlusion_start_s = 16;
    o.occlusion_s = 2;
    video_ = (fs::temp_directory_path() / "topocover_track_test.avi").string();
    Result<RenderSummary> s = RenderVideo(
        *truth_, *floor_, cv::imread((kArena / "background.png").string()), o, video_);
    ASSERT_TRUE(s.ok()) << s.error().ToString();
    ASSERT_TRUE(WriteTruthPixelsCsv(video_ + ".truth.csv", s->truth_px).ok());
    frames_ = s->frames;
  }
  static void TearDownTestSuite() {
    delete floor_;
    delete truth_;
  }
  static FloorCalibration* floor_;
  static std::vector<TruthPose>* truth_;
  static std::string video_;
  static long long frames_;
};

FloorCalibration* RenderedArena::floor_ = nullptr;
std::vector<TruthPose>* RenderedArena::truth_ = nullptr;
std::string RenderedArena::video_;
long long RenderedArena::frames_ = 0;

TEST_F(RenderedArena, TracksEveryVisibleFrameWithinAFewTenthsOfAPixel) {
  Result<TrackVideoResult> r = TrackVideo(video_, floor_, TrackVideoOptions{});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->frames, frames_);
  EXPECT_FALSE(r->damage.has_value());
  Result<TruthComparison> c = CompareWithTruth(r->points, video_ + ".truth.csv");
  ASSERT_TRUE(c.ok());
  std::printf(
      "ours: visible %lld tracked %lld hidden-but-tracked %lld rms %.3f max %.3f px, "
      "%.0f fps\n",
      c->visible, c->tracked_visible, c->tracked_invisible, c->rms_px, c->max_px,
      r->processing_fps);
  EXPECT_GE(static_cast<double>(c->tracked_visible), 0.995 * c->visible);
  EXPECT_LE(c->rms_px, 0.3);
  EXPECT_LT(c->max_px, 3.0);           // never on a distractor (they are 100+ px away)
  EXPECT_EQ(c->tracked_invisible, 0);  // occluded frames are lost, not guessed
  EXPECT_GE(c->visible, frames_ - 31);
  EXPECT_LE(c->visible, frames_ - 29);  // 2 s at 15 fps hidden
}

TEST_F(RenderedArena, PathLengthInMillimetresWithinOnePercent) {
  Result<TrackVideoResult> r = TrackVideo(video_, floor_, TrackVideoOptions{});
  ASSERT_TRUE(r.ok());
  // The truth's length over the rendered frames.
  double truth_mm = 0;
  const double dt = 1.0 / 15;
  for (long long k = 1; k < frames_; ++k) {
    const TruthPose a = TruthAt(*truth_, (k - 1) * dt), b = TruthAt(*truth_, k * dt);
    truth_mm += std::hypot(b.x_mm - a.x_mm, b.y_mm - a.y_mm);
  }
  ASSERT_TRUE(r->path_length_mm.has_value());
  std::printf("path %.1f mm against the truth's %.1f mm\n", *r->path_length_mm, truth_mm);
  EXPECT_NEAR(*r->path_length_mm, truth_mm, 0.01 * truth_mm);
}

TEST_F(RenderedArena, TheOpenCvBaselineRunsOnTheSameVideo) {
  TrackVideoOptions o;
  o.detector = Detector::kOpenCv;
  Result<TrackVideoResult> r = TrackVideo(video_, floor_, o);
  ASSERT_TRUE(r.ok());
  Result<TruthComparison> c = CompareWithTruth(r->points, video_ + ".truth.csv");
  ASSERT_TRUE(c.ok());
  std::printf(
      "opencv: visible %lld tracked %lld hidden-but-tracked %lld rms %.3f max %.3f px, "
      "%.0f fps\n",
      c->visible, c->tracked_visible, c->tracked_invisible, c->rms_px, c->max_px,
      r->processing_fps);
  EXPECT_GT(c->tracked_visible, 0);
}

TEST_F(RenderedArena, ATruncatedVideoKeepsWhatWasTrackedAndSaysSo) {
  const std::string cut =
      (fs::temp_directory_path() / "topocover_track_cut.avi").string();
  {
    std::ifstream in(video_, std::ios::binary);
    std::ofstream out(cut, std::ios::binary);
    std::vector<char> half(static_cast<std::size_t>(fs::file_size(video_) / 2));
    in.read(half.data(), static_cast<std::streamsize>(half.size()));
    out.write(half.data(), static_cast<std::streamsize>(half.size()));
  }
  Result<TrackVideoResult> r = TrackVideo(cut, floor_, TrackVideoOptions{});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_TRUE(r->damage.has_value());
  EXPECT_NE(r->damage->find(cut), std::string::npos) << *r->damage;  // names the file
  EXPECT_GT(r->tracked, frames_ / 4);
  EXPECT_LT(r->frames, frames_);
}

TEST_F(RenderedArena, TheMarkGivesTheHeadingOnTheFloor) {
  TrackVideoOptions o;
  o.tracker.mark_polarity = 1;  // the renderer's mark is lighter than the body
  Result<TrackVideoResult> r = TrackVideo(video_, floor_, o);
  ASSERT_TRUE(r.ok());
  std::vector<double> errors;
  for (const TrackPoint& p : r->points) {
    if (p.lost) {
      EXPECT_FALSE(p.heading_rad.has_value());
      continue;
    }
    ASSERT_TRUE(p.heading_rad.has_value()) << "frame " << p.frame;
    const double truth = TruthAt(*truth_, p.t_s).theta_rad;
    errors.push_back(
        std::abs(std::remainder(*p.heading_rad - truth, 2 * std::numbers::pi)));
  }
  ASSERT_FALSE(errors.empty());
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], worst = errors.back();
  std::printf("heading error: median %.2f, max %.2f degrees over %zu frames\n",
              median * 180 / std::numbers::pi, worst * 180 / std::numbers::pi,
              errors.size());
  EXPECT_LT(median, 3.0 * std::numbers::pi / 180);
  EXPECT_LT(worst, 12.0 * std::numbers::pi / 180);
  // Without a mark there is no heading.
  Result<TrackVideoResult> plain = TrackVideo(video_, floor_, TrackVideoOptions{});
  for (const TrackPoint& p : plain->points) EXPECT_FALSE(p.heading_rad.has_value());
}

TEST_F(RenderedArena, TheOverlayVideoHasEveryFrame) {
  TrackVideoOptions o;
  o.overlay_video_path =
      (fs::temp_directory_path() / "topocover_overlay_test.avi").string();
  Result<TrackVideoResult> r = TrackVideo(video_, floor_, o);
  ASSERT_TRUE(r.ok());
  cv::VideoCapture cap(o.overlay_video_path, cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened());
  long long n = 0;
  cv::Mat frame;
  while (cap.read(frame)) ++n;
  EXPECT_EQ(n, r->frames);
  o.overlay_video_path = "/nonexistent/dir/overlay.avi";
  Result<TrackVideoResult> bad = TrackVideo(video_, floor_, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().ToString().find("overlay"), std::string::npos);
}

TEST_F(RenderedArena, EachFrameComesWithItsChromaAndTheBackgroundsInColour) {
  // The video is MJPEG (chroma subsampled); the background's red discs are red in the
  // background's chroma and the grey robot is neutral in the frame's.
  long long seen = 0, neutral = 0;
  double background_cr_max = 0;
  TrackVideoOptions o;
  o.on_frame = [&](const TrackFrame& f, const TrackPoint& p) {
    ASSERT_FALSE(f.cb.empty());
    ASSERT_EQ(f.cb.size(), f.cr.size());
    ASSERT_EQ(f.background_cb.size(), f.cb.size());
    ASSERT_EQ(f.background_cr.size(), f.cb.size());
    EXPECT_EQ(f.grey.size(), f.background.size());
    EXPECT_EQ(f.grey.cols % f.cb.cols, 0);
    EXPECT_EQ(f.grey.rows % f.cb.rows, 0);
    cv::minMaxLoc(f.background_cr, nullptr, &background_cr_max);
    if (p.lost) return;
    ++seen;
    const int x = static_cast<int>(p.u_px * f.cb.cols / f.grey.cols),
              y = static_cast<int>(p.v_px * f.cb.rows / f.grey.rows);
    if (std::abs(f.cb.at<uchar>(y, x) - 128) <= 6 &&
        std::abs(f.cr.at<uchar>(y, x) - 128) <= 6)
      ++neutral;
  };
  Result<TrackVideoResult> r = TrackVideo(video_, floor_, o);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(seen, r->tracked);
  EXPECT_GE(neutral, 0.99 * seen);
  EXPECT_GT(background_cr_max, 160);
}

TEST_F(RenderedArena, EveryFrameReachesTheTrackerAsDecodedInOrderWithItsTime) {
  // The tracking pass decodes ahead on a thread of its own: each frame it hands on
  // must be the one the reader gives at that place, with that frame's time.
  Result<VideoReader> reader = VideoReader::Open(video_);
  ASSERT_TRUE(reader.ok()) << reader.error().ToString();
  std::vector<double> sums, times;
  cv::Mat luma, full;
  while (reader->Read(&luma)) {
    if (reader->range() == LumaRange::kLimited) {
      StretchToFullRange(luma, &full);
    } else {
      full = luma;
    }
    sums.push_back(cv::sum(full)[0]);
    times.push_back(reader->time_s());
  }
  ASSERT_GT(sums.size(), 100u);
  long long k = 0;
  TrackVideoOptions o;
  o.on_frame = [&](const TrackFrame& f, const TrackPoint& p) {
    ASSERT_EQ(p.frame, k);
    ASSERT_LT(static_cast<std::size_t>(k), sums.size());
    EXPECT_EQ(cv::sum(f.grey)[0], sums[k]) << "frame " << k;
    EXPECT_DOUBLE_EQ(p.t_s, times[k]) << "frame " << k;
    ++k;
  };
  Result<TrackVideoResult> r = TrackVideo(video_, floor_, o);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(static_cast<std::size_t>(k), sums.size());
}

TEST(TrackVideo, AnImageSequenceWithAFrameOfAnotherSizeEndsThereAndSaysSo) {
  const fs::path dir = fs::temp_directory_path() / "topocover_track_sizes";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (int k = 0; k < 12; ++k) {
    cv::Mat f(k == 7 ? 100 : 120, 160, CV_8UC3, cv::Scalar::all(150));
    cv::circle(f, {30 + 5 * k, 60}, 12, cv::Scalar::all(40), cv::FILLED);
    char name[32];
    std::snprintf(name, sizeof name, "%03d.png", k);
    ASSERT_TRUE(cv::imwrite((dir / name).string(), f));
  }
  TrackVideoOptions o;
  o.tracker.radius_px = 12;
  o.background_samples = 12;
  o.on_frame = [](const TrackFrame&, const TrackPoint&) {};
  Result<TrackVideoResult> r = TrackVideo((dir / "*.png").string(), nullptr, o);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->frames, 7);
  ASSERT_TRUE(r->damage.has_value());
  EXPECT_NE(r->damage->find("frame 7 is 160 x 100"), std::string::npos) << *r->damage;
}

TEST(TrackVideo, ARobotOfAFewPixelsIsTrackedInEveryFrame) {
  // A wide view of a large arena makes the robot small in the image: at 5 to 9 px
  // its whole outline has fewer edge pixels than a large circle's confidence is
  // counted over, and must still count as whole.
  for (int radius : {5, 6, 8, 9}) {
    const fs::path dir = fs::temp_directory_path() / "topocover_track_small";
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (int k = 0; k < 12; ++k) {
      // Drawn 8 times finer and averaged: a soft edge at sub-pixel centres.
      cv::Mat big(120 * 8, 200 * 8, CV_8UC1, cv::Scalar::all(190));
      cv::circle(big, {(40 + 9 * k) * 8 + 3, 60 * 8 + 5}, radius * 8, cv::Scalar::all(45),
                 cv::FILLED);
      cv::Mat f;
      cv::resize(big, f, cv::Size(200, 120), 0, 0, cv::INTER_AREA);
      char name[32];
      std::snprintf(name, sizeof name, "%03d.png", k);
      ASSERT_TRUE(cv::imwrite((dir / name).string(), f));
    }
    TrackVideoOptions o;
    o.tracker.radius_px = radius;
    o.background_samples = 12;
    Result<TrackVideoResult> r = TrackVideo((dir / "*.png").string(), nullptr, o);
    ASSERT_TRUE(r.ok()) << r.error().ToString();
    EXPECT_EQ(r->tracked, 12) << "radius " << radius;
    // A pixel b of the fine drawing is at (b + 0.5) / 8 - 0.5 in the frame.
    for (const TrackPoint& p : r->points) {
      if (p.lost) continue;
      EXPECT_NEAR(p.u_px, 40 + 9 * p.frame + 3.5 / 8 - 0.5, 0.3) << "radius " << radius;
      EXPECT_NEAR(p.v_px, 60 + 5.5 / 8 - 0.5, 0.3) << "radius " << radius;
    }
  }
}

TEST(TrackVideo, FootageWithoutARobotFindsNone) {
  const std::string vtest = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
  if (!fs::exists(vtest)) GTEST_FAIL() << "opencv-doc is not installed";
  TrackVideoOptions o;
  o.tracker.radius_px = 12;
  Result<TrackVideoResult> r = TrackVideo(vtest, nullptr, o);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_GT(r->frames, 700);
  EXPECT_EQ(r->tracked, 0);
}

TEST(TrackVideo, MissingAndCorruptFilesAreErrors) {
  TrackVideoOptions o;
  o.tracker.radius_px = 12;
  Result<TrackVideoResult> a = TrackVideo("/nonexistent.avi", nullptr, o);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().source, "/nonexistent.avi");
  const std::string garbage =
      (fs::temp_directory_path() / "topocover_garbage.avi").string();
  {
    std::ofstream out(garbage);
    out << "not a video at all";
  }
  Result<TrackVideoResult> b = TrackVideo(garbage, nullptr, o);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().source, garbage);
  Result<TrackVideoResult> c = TrackVideo(garbage, nullptr, TrackVideoOptions{});
  ASSERT_FALSE(c.ok());  // no radius and no calibration
}

// The floor positions' RMS error against the truth, over the tracked frames.
double FloorRmsMm(const TrackVideoResult& r, const std::vector<TruthPose>& truth) {
  double sum = 0;
  int n = 0;
  for (const TrackPoint& p : r.points) {
    if (p.lost || !p.floor_mm) continue;
    const TruthPose t = TruthAt(truth, truth.front().t_s + p.t_s);
    sum += std::pow(p.floor_mm->x - t.x_mm, 2) + std::pow(p.floor_mm->y - t.y_mm, 2);
    ++n;
  }
  return n ? std::sqrt(sum / n) : INFINITY;
}

// The overhead arena's floor calibration from its 69 points.
FloorCalibration ArenaFloor() {
  Result<std::vector<FloorCorrespondence>> pts =
      LoadFloorPoints((kArena / "calibrationPoints.xml").string());
  EXPECT_TRUE(pts.ok());
  Result<FloorSummary> f = CalibrateFloor(*pts, FloorOptions{}, nullptr, false);
  EXPECT_TRUE(f.ok());
  return f ? f->calibration : FloorCalibration{};
}

// `truth` rendered through `floor` over the arena's background into `name` (in the
// temporary folder); the video's path.
std::string RenderOverArena(const std::vector<TruthPose>& truth,
                            const FloorCalibration& floor, const RenderOptions& o,
                            const std::string& name) {
  const std::string video = (fs::temp_directory_path() / name).string();
  Result<RenderSummary> s = RenderVideo(
      truth, floor, cv::imread((kArena / "background.png").string()), o, video);
  EXPECT_TRUE(s.ok()) << s.error().ToString();
  return video;
}

TEST(TrackVideo, ATallRobotIsPlacedUnderItsTop) {
  // A 30 mm cylinder (a Khepera's height) rendered in parallax: tracked at its top's
  // height, its floor positions are within half a millimetre of the truth (measured
  // 0.20 mm); taken as flat, off by the top's displacement outwards (1.9 mm on this
  // path, which runs 170 to 350 mm from the camera's nadir).
  const FloorCalibration floor = ArenaFloor();
  const std::vector<TruthPose> truth = Zigzag();
  RenderOptions o;
  o.robot_height_mm = 30;
  const std::string video = RenderOverArena(truth, floor, o, "topocover_tall.avi");
  TrackVideoOptions tall, flat;
  tall.tracker.robot_height_mm = 30;
  Result<TrackVideoResult> at_top = TrackVideo(video, &floor, tall);
  Result<TrackVideoResult> on_floor = TrackVideo(video, &floor, flat);
  ASSERT_TRUE(at_top.ok() && on_floor.ok());
  EXPECT_GE(at_top->tracked, 0.99 * at_top->frames);
  const double rms_top = FloorRmsMm(*at_top, truth),
               rms_flat = FloorRmsMm(*on_floor, truth);
  std::printf("floor RMS: %.2f mm at the top's height, %.2f mm taken as flat\n", rms_top,
              rms_flat);
  EXPECT_LE(rms_top, 0.5);
  EXPECT_GT(rms_flat, 1.0);
}

TEST(TrackVideo, AMarkAboveTheTopIsReadAtItsHeight) {
  // A 30 mm robot whose heading mark stands on a stalk 70 mm up: seen from the
  // camera it lies up to 2 px outwards of where a mark on the top would be (this path
  // runs 170 to 350 mm from the nadir). Read round the robot's axis at the mark's
  // height, the heading is as good as a mark on the top gives (median under 3
  // degrees; measured 0.5); read on the top's ring, 15 degrees off in the median.
  const FloorCalibration floor = ArenaFloor();
  const std::vector<TruthPose> truth = Zigzag();
  RenderOptions o;
  o.robot_height_mm = 30;
  o.mark_height_mm = 70;
  const std::string video = RenderOverArena(truth, floor, o, "topocover_mark_above.avi");
  auto median_error = [&](double mark_height) {
    TrackVideoOptions t;
    t.tracker.robot_height_mm = 30;
    t.tracker.mark_polarity = 1;
    t.tracker.mark_height_mm = mark_height;
    Result<TrackVideoResult> r = TrackVideo(video, &floor, t);
    EXPECT_TRUE(r.ok());
    std::vector<double> errors;
    for (const TrackPoint& p : r->points) {
      if (p.lost || !p.heading_rad) continue;
      errors.push_back(std::abs(std::remainder(
          *p.heading_rad - TruthAt(truth, truth.front().t_s + p.t_s).theta_rad,
          2 * std::numbers::pi)));
    }
    EXPECT_GT(errors.size(), 0.95 * r->frames);
    std::sort(errors.begin(), errors.end());
    return errors.empty() ? 1e9 : errors[errors.size() / 2] * 180 / std::numbers::pi;
  };
  const double at_height = median_error(70), on_top = median_error(-1);
  std::printf("heading error, median: %.2f degrees read at 70 mm, %.2f on the top\n",
              at_height, on_top);
  EXPECT_LT(at_height, 3.0);
  EXPECT_LT(at_height, on_top);
}

}  // namespace
}  // namespace topocover
