// Reading video as luma: the frames equal OpenCV's colour decode turned grey, and
// their chroma planes the chroma of what was encoded, for
// the codecs cameras and capture cards write (and a colour-only one, PNG), with the
// container's frame rate, frame count and times; missing, foreign and truncated files are
// told apart.
#include "topocover/vision/video_reader.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace topocover {
namespace {

namespace fs = std::filesystem;

// The real overhead arena's background (its colours and texture) with a moving
// disc.
cv::Mat Pattern(int k) {
  static const cv::Mat background = [] {
    cv::Mat b = cv::imread(
        (fs::path(TOPOCOVER_DATASETS_DIR) / "overhead-arena" / "background.png")
            .string());
    cv::resize(b, b, {320, 240}, 0, 0, cv::INTER_AREA);
    return b;
  }();
  cv::Mat f = background.clone();
  cv::circle(f, {40 + 8 * k, 120}, 20, {30, 200, 250}, cv::FILLED, cv::LINE_AA);
  return f;
}

struct Written {
  std::string path;
  int frames = 0;
};

Written Write(const std::string& name, int fourcc) {
  const std::string path = (fs::temp_directory_path() / name).string();
  cv::VideoWriter w(path, cv::CAP_FFMPEG, fourcc, 25.0, {320, 240});
  if (!w.isOpened()) return {};
  for (int k = 0; k < 20; ++k) w.write(Pattern(k));
  return {path, 20};
}

struct Codec {
  const char* file;
  int fourcc;
  LumaRange range;  // what FFmpeg's encoder writes from OpenCV's colour frames
};

struct Errors {
  double bias = 0, mean_abs = 0, largest = 0;
};
Errors Compare(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::subtract(a, b, d, cv::noArray(), CV_32F);
  Errors e;
  e.bias = cv::mean(d)[0];
  e.mean_abs = cv::mean(cv::abs(d))[0];
  cv::minMaxLoc(cv::abs(d), nullptr, &e.largest);
  return e;
}

class VideoReaderCodecs : public ::testing::TestWithParam<Codec> {};

TEST_P(VideoReaderCodecs, FramesEqualOpenCvsDecodeTurnedGrey) {
  const Written v = Write(GetParam().file, GetParam().fourcc);
  ASSERT_FALSE(v.path.empty()) << "this FFmpeg cannot write " << GetParam().file;
  Result<VideoReader> reader = VideoReader::Open(v.path);
  ASSERT_TRUE(reader.ok()) << reader.error().ToString();
  EXPECT_EQ(reader->width(), 320);
  EXPECT_EQ(reader->height(), 240);
  EXPECT_NEAR(reader->fps(), 25.0, 1e-6);
  EXPECT_EQ(reader->frame_count(), v.frames);
  cv::VideoCapture cap(v.path, cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened());
  cv::Mat colour, opencv_grey, luma, grey, source_grey;
  int n = 0;
  while (reader->Read(&luma)) {
    ASSERT_TRUE(cap.read(colour)) << "frame " << n;
    ASSERT_EQ(luma.type(), CV_8UC1);
    ASSERT_EQ(luma.size(), cv::Size(320, 240));
    EXPECT_EQ(reader->range(), GetParam().range) << "frame " << n;
    if (reader->range() == LumaRange::kLimited)
      StretchToFullRange(luma, &grey);
    else
      grey = luma;
    cv::cvtColor(colour, opencv_grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(Pattern(n), source_grey, cv::COLOR_BGR2GRAY);
    // Against the grey of what was encoded: no bias beyond rounding, and no worse
    // than OpenCV's colour decode turned grey (which loses about a grey level).
    const Errors ours = Compare(grey, source_grey),
                 opencv = Compare(opencv_grey, source_grey);
    EXPECT_LE(std::abs(ours.bias), 0.75) << "frame " << n;
    EXPECT_LE(ours.mean_abs, opencv.mean_abs + 0.1) << "frame " << n;
    EXPECT_LE(ours.largest, opencv.largest + 2) << "frame " << n;
    // And the two agree to about a grey level.
    EXPECT_LE(Compare(grey, opencv_grey).mean_abs, 1.5) << "frame " << n;
    // The chroma planes, brought to full range and the frame's size, equal the
    // chroma of what was encoded to within what compression and subsampling lose.
    cv::Mat cb, cr, source_ycrcb, source[3];
    ASSERT_TRUE(reader->Chroma(&cb, &cr)) << "frame " << n;
    ASSERT_EQ(cb.type(), CV_8UC1);
    ASSERT_EQ(cb.size(), cr.size());
    if (reader->range() == LumaRange::kLimited) {
      StretchChromaToFullRange(cb, &cb);
      StretchChromaToFullRange(cr, &cr);
    }
    cv::resize(cb, cb, {320, 240}, 0, 0, cv::INTER_LINEAR);
    cv::resize(cr, cr, {320, 240}, 0, 0, cv::INTER_LINEAR);
    cv::cvtColor(Pattern(n), source_ycrcb, cv::COLOR_BGR2YCrCb);
    cv::split(source_ycrcb, source);
    const Errors cr_error = Compare(cr, source[1]), cb_error = Compare(cb, source[2]);
    if (n == 0) {
      std::printf("%s chroma %dx%d: Cr bias %.2f mean %.2f, Cb bias %.2f mean %.2f\n",
                  GetParam().file, cb.cols, cb.rows, cr_error.bias, cr_error.mean_abs,
                  cb_error.bias, cb_error.mean_abs);
    }
    EXPECT_LE(std::abs(cr_error.bias), 1.0) << "frame " << n;
    EXPECT_LE(std::abs(cb_error.bias), 1.0) << "frame " << n;
    EXPECT_LE(cr_error.mean_abs, 2.0) << "frame " << n;
    EXPECT_LE(cb_error.mean_abs, 2.0) << "frame " << n;
    EXPECT_NEAR(reader->time_s(), n / 25.0, 1e-6);
    ++n;
  }
  EXPECT_FALSE(cap.read(colour));
  EXPECT_EQ(n, v.frames);
  EXPECT_TRUE(reader->damage().empty()) << reader->damage();
}

INSTANTIATE_TEST_SUITE_P(
    CamerasAndCaptureCards, VideoReaderCodecs,
    ::testing::Values(
        Codec{"topocover_vr_mjpg.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
              LumaRange::kFull},
        Codec{"topocover_vr_fmp4.avi", cv::VideoWriter::fourcc('F', 'M', 'P', '4'),
              LumaRange::kLimited},
        Codec{"topocover_vr_h264.mkv", cv::VideoWriter::fourcc('H', '2', '6', '4'),
              LumaRange::kLimited},
        Codec{"topocover_vr_i420.avi", cv::VideoWriter::fourcc('I', '4', '2', '0'),
              LumaRange::kLimited},
        Codec{"topocover_vr_png.avi", cv::VideoWriter::fourcc('M', 'P', 'N', 'G'),
              LumaRange::kFull}),
    [](const ::testing::TestParamInfo<Codec>& param) {
      std::string name = param.param.file + std::string("topocover_vr_").size();
      return name.substr(0, name.find('.'));
    });

TEST(VideoReader, MissingAndForeignFilesAreErrorsNamingTheFile) {
  Result<VideoReader> missing = VideoReader::Open("/nonexistent/video.avi");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().source, "/nonexistent/video.avi");
  EXPECT_NE(missing.error().message.find("no such"), std::string::npos);
  const std::string text = (fs::temp_directory_path() / "topocover_vr_text.avi").string();
  {
    std::ofstream out(text);
    out << "not a video at all\n";
  }
  Result<VideoReader> foreign = VideoReader::Open(text);
  ASSERT_FALSE(foreign.ok());
  EXPECT_EQ(foreign.error().source, text);
}

TEST(VideoReader, ATruncatedFileGivesTheFramesBeforeTheCut) {
  const Written v =
      Write("topocover_vr_cut_src.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
  ASSERT_FALSE(v.path.empty());
  const std::string cut = (fs::temp_directory_path() / "topocover_vr_cut.avi").string();
  fs::copy_file(v.path, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  Result<VideoReader> reader = VideoReader::Open(cut);
  ASSERT_TRUE(reader.ok()) << reader.error().ToString();
  cv::Mat grey;
  int n = 0;
  while (reader->Read(&grey)) ++n;
  EXPECT_GT(n, 3);
  EXPECT_LT(n, v.frames);
  EXPECT_EQ(reader->frame_count(), v.frames);  // the container's stated length
}

}  // namespace
}  // namespace topocover
