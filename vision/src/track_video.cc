#include "topocover/vision/track_video.h"

#include "topocover/core/csv_table.h"
#include "topocover/core/text_file.h"
#include "topocover/vision/video_reader.h"

#include "frame_prefetch.h"
#include "frame_source.h"
#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace topocover {
namespace {

// "W x H" of an image.
std::string SizeText(const cv::Mat& m) {
  return std::to_string(m.cols) + " x " + std::to_string(m.rows);
}

// One frame of the overlay video: the detection drawn over the frame.
void DrawOverlayFrame(const cv::Mat& frame, const TrackPoint& p, double radius,
                      const FloorCalibration* floor, double height_mm,
                      double min_confidence, cv::VideoWriter* out) {
  cv::Mat canvas;
  if (frame.channels() == 1) {
    cv::cvtColor(frame, canvas, cv::COLOR_GRAY2BGR);
  } else {
    canvas = frame.clone();
  }
  if (p.lost) {
    cv::putText(canvas, "lost", {8, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 0, 255}, 2);
  } else {
    // Green where the whole outline was seen, orange where part of it was; the
    // confidence (the fraction seen) beside it.
    const cv::Point2d c(p.u_px, p.v_px);
    const cv::Scalar colour =
        p.confidence >= min_confidence ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 150, 255);
    cv::circle(canvas, c, static_cast<int>(std::lround(radius)), colour, 1, cv::LINE_AA);
    cv::putText(canvas, fmt::format("{:.2f}", p.confidence),
                cv::Point(static_cast<int>(c.x + radius + 3), static_cast<int>(c.y)),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
    cv::drawMarker(canvas, c, {0, 0, 255}, cv::MARKER_CROSS, 7, 1);
    if (p.heading_rad) {
      cv::Point2d tip = c + cv::Point2d(radius * std::cos(*p.heading_rad),
                                        radius * std::sin(*p.heading_rad));
      if (floor && p.floor_mm) {
        const Point2d f = FloorToImage(*floor,
                                       {p.floor_mm->x + 25 * std::cos(*p.heading_rad),
                                        p.floor_mm->y + 25 * std::sin(*p.heading_rad)},
                                       height_mm);
        tip = {f.x, f.y};
      }
      cv::line(canvas, c, tip, {255, 0, 0}, 2, cv::LINE_AA);
    }
  }
  cv::putText(canvas, std::to_string(p.frame), {8, canvas.rows - 8},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1);
  out->write(canvas);
}

}  // namespace

bool TrackVideoOptions::IsValid(std::string* error) const {
  if (!tracker.IsValid(error)) return false;
  if (background_samples < 3 || background_samples > 1000) {
    if (error) *error = "background samples must be 3 to 1000";
    return false;
  }
  if (smoothing_frames < 1 || smoothing_frames % 2 == 0 || smoothing_frames > 101) {
    if (error) *error = "smoothing must be an odd number of frames from 1 to 101";
    return false;
  }
  if (!(sequence_fps > 0)) {
    if (error) *error = "the sequence's frame rate must be positive";
    return false;
  }
  return true;
}

Result<TrackVideoResult> TrackVideo(const std::string& path,
                                    const FloorCalibration* floor,
                                    const TrackVideoOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) return Error{why, "tracking options"};
  if (o.tracker.radius_px <= 0 && !floor) {
    return Error{"the robot's radius in pixels is needed, or a floor calibration", path};
  }
  Result<FrameSource> first = FrameSource::Open(path, o.sequence_fps);
  if (!first) return first.error();
  cv::Mat frame;
  if (!first->Read(&frame)) return Error{"the video has no readable frame", path};
  if (floor) {
    if (Status s = CheckImageSize(floor->camera, frame.cols, frame.rows, "video", path);
        !s) {
      return s.error();
    }
  }
  // The robot's image radius (at the image centre, from the calibration, unless
  // given): the robot, with the detector's tolerance, must fit in the frame.
  double radius = o.tracker.radius_px;
  if (radius <= 0) {
    const double h = o.tracker.robot_height_mm;
    const auto c = ImageToFloor(*floor, {floor->camera.cx, floor->camera.cy}, h);
    radius = c ? ImageRadius(*floor, *c, o.tracker.robot_diameter_mm, h) : 10.0;
  }
  if (!(radius >= 1 && 2.4 * radius < std::min(frame.cols, frame.rows))) {
    return Error{fmt::format("the robot's image radius is {:g} px (from {}); in a {} "
                             "video it must be from 1 px to {:g} px",
                             radius,
                             o.tracker.radius_px > 0
                                 ? "the radius given"
                                 : "its diameter and height through the calibration",
                             SizeText(frame), std::min(frame.cols, frame.rows) / 2.4),
                 path, 0, 0, o.tracker.radius_px > 0 ? "radius_px" : "robot_diameter_mm"};
  }
  // Background: given, or the median of frames spread over the video; its chroma
  // too when on_frame wants the frames' colour.
  const bool colour = static_cast<bool>(o.on_frame);
  cv::Mat background, background_cb, background_cr, cb, cr;
  const bool video_has_chroma = colour && first->Chroma(&cb, &cr);
  const cv::Size chroma_size = video_has_chroma ? cb.size() : cv::Size();
  if (!o.background_path.empty()) {
    background = cv::imread(o.background_path, cv::IMREAD_GRAYSCALE);
    if (background.empty())
      return Error{"cannot read the background image", o.background_path};
    if (background.size() != frame.size()) {
      return Error{"the background is " + SizeText(background) + " but the video is " +
                       SizeText(frame),
                   o.background_path};
    }
    if (video_has_chroma && ChromaOfImage(cv::imread(o.background_path, cv::IMREAD_COLOR),
                                          &background_cb, &background_cr)) {
      cv::resize(background_cb, background_cb, chroma_size, 0, 0, cv::INTER_AREA);
      cv::resize(background_cr, background_cr, chroma_size, 0, 0, cv::INTER_AREA);
    }
  } else {
    const long long total = first->total();
    const long long step = std::max<long long>(1, total / o.background_samples);
    std::vector<cv::Mat> samples{first->FullRange(frame).clone()}, samples_cb, samples_cr;
    if (video_has_chroma) {
      samples_cb.push_back(cb.clone());
      samples_cr.push_back(cr.clone());
    }
    // Frames between the samples are skipped, undecoded where the codec allows.
    for (long long index = 1; static_cast<int>(samples.size()) < o.background_samples;
         ++index) {
      if (index % step != 0) {
        if (!first->Skip()) break;
        continue;
      }
      // A frame of another size ends the samples; the tracking pass stops there too.
      if (!first->Read(&frame) || frame.size() != samples.front().size()) break;
      samples.push_back(first->FullRange(frame).clone());
      if (video_has_chroma && first->Chroma(&cb, &cr) && cb.size() == chroma_size) {
        samples_cb.push_back(cb.clone());
        samples_cr.push_back(cr.clone());
      }
    }
    background = MedianBackground(samples);
    if (video_has_chroma && samples_cb.size() == samples.size()) {
      background_cb = MedianBackground(samples_cb);
      background_cr = MedianBackground(samples_cr);
    }
  }
  // With a given background the first pass is not needed: go on from the frame
  // already read (one decoding pass in all).
  const bool first_pass = o.background_path.empty();
  Result<FrameSource> source =
      first_pass ? FrameSource::Open(path, o.sequence_fps) : std::move(first);
  if (!source) return source.error();
  bool have_frame = !first_pass;  // `frame` holds frame 0, not processed yet
  TrackVideoResult r;
  r.video_fps = source->fps();
  r.background = background;
  Tracker tracker(o.tracker, background, floor);
  const auto t0 = std::chrono::steady_clock::now();
  auto last_report = t0;
  cv::VideoWriter overlay;
  if (!o.overlay_video_path.empty()) {
    const std::filesystem::path dir =
        std::filesystem::path(o.overlay_video_path).parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
      return Error{"cannot write the overlay video: no folder " + dir.string(),
                   o.overlay_video_path};
    }
    overlay.open(o.overlay_video_path, cv::CAP_FFMPEG,
                 cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), source->fps(), frame.size(),
                 true);
    if (!overlay.isOpened()) {
      return Error{"cannot write the overlay video", o.overlay_video_path};
    }
  }
  TrackFrame shown;
  shown.background = background;
  std::string size_damage;
  // Decoded a few frames ahead of the tracker, on a thread of its own where the
  // decoder runs on one (frame_prefetch.h).
  FrameParts parts;
  parts.full_range = static_cast<bool>(o.on_frame) || overlay.isOpened();
  parts.chroma = !background_cb.empty();
  FramePrefetch frames(std::move(*source), parts, have_frame ? &frame : nullptr);
  DecodedFrame f;
  for (long long k = 0; frames.Next(&f); ++k) {
    if (f.grey.size() != background.size()) {  // the path up to it is kept
      size_damage = fmt::format("frame {} is {} but the video's frames are {}", k,
                                SizeText(f.grey), SizeText(background));
      break;
    }
    const double t = f.t_s;
    TrackPoint p;
    if (o.detector == Detector::kTopocover) {
      p = tracker.Process(f.grey, k, t, frames.range());
    } else {
      p.frame = k;
      p.t_s = t;
      p.u_px = p.v_px = std::nan("");
      if (const std::optional<Point2d> c =
              HoughCirclesBaseline(f.grey, radius, frames.range())) {
        p.u_px = c->x;
        p.v_px = c->y;
        p.confidence = 1.0;
        p.lost = false;
        if (floor) p.floor_mm = ImageToFloor(*floor, *c, o.tracker.robot_height_mm);
      }
    }
    r.points.push_back(p);
    if (o.on_frame) {
      shown.grey = f.grey_full;
      shown.cb.release();
      shown.cr.release();
      shown.background_cb.release();
      shown.background_cr.release();
      if (!background_cb.empty() && !f.cb.empty() &&
          f.cb.size() == background_cb.size()) {
        shown.cb = f.cb;
        shown.cr = f.cr;
        shown.background_cb = background_cb;
        shown.background_cr = background_cr;
      }
      o.on_frame(shown, p);
    }
    if (overlay.isOpened())
      DrawOverlayFrame(f.grey_full, p, radius, floor, o.tracker.robot_height_mm,
                       o.tracker.min_confidence, &overlay);
    const auto now = std::chrono::steady_clock::now();
    if (o.progress && std::chrono::duration<double>(now - last_report).count() > 0.25) {
      o.progress(k + 1, frames.total(), std::chrono::duration<double>(now - t0).count());
      last_report = now;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.frames = static_cast<long long>(r.points.size());
  r.processing_fps = seconds > 0 ? r.frames / seconds : 0.0;
  // Damage: the reader says why it stopped, or the video is shorter than it says.
  const std::string stopped = size_damage.empty() ? frames.damage() : size_damage;
  if (!stopped.empty() || (frames.total() > 0 && r.frames + 1 < frames.total())) {
    r.damage = path + ": the video ended at frame " + std::to_string(r.frames) +
               (frames.total() > 0 ? " of " + std::to_string(frames.total()) : "") +
               " (" + (stopped.empty() ? "truncated or damaged" : stopped) +
               "); the path up to there is kept";
  }
  if (o.smoothing_frames > 1) {
    // Centred moving average within each run of consecutive tracked frames.
    const int half = o.smoothing_frames / 2;
    std::vector<TrackPoint> raw = r.points;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k].lost) continue;
      double su = 0, sv = 0, sx = 0, sy = 0;
      int n = 0, nf = 0;
      for (long j = static_cast<long>(k) - half; j <= static_cast<long>(k) + half; ++j) {
        if (j < 0 || j >= static_cast<long>(raw.size()) || raw[j].lost) continue;
        bool contiguous = true;  // no loss between k and j
        for (long m = std::min<long>(j, k); m <= std::max<long>(j, k); ++m)
          contiguous = contiguous && !raw[m].lost;
        if (!contiguous) continue;
        su += raw[j].u_px;
        sv += raw[j].v_px;
        ++n;
        if (raw[j].floor_mm) {
          sx += raw[j].floor_mm->x;
          sy += raw[j].floor_mm->y;
          ++nf;
        }
      }
      r.points[k].u_px = su / n;
      r.points[k].v_px = sv / n;
      if (nf == n && nf > 0) r.points[k].floor_mm = Point2d{sx / nf, sy / nf};
    }
  }
  const TrackPoint* prev = nullptr;
  double mm = 0;
  bool have_mm = floor != nullptr;
  for (const TrackPoint& p : r.points) {
    if (p.lost) {
      ++r.lost;
      continue;
    }
    ++r.tracked;
    if (p.confidence < o.tracker.min_confidence) ++r.partial;
    if (prev) {
      r.path_length_px += std::hypot(p.u_px - prev->u_px, p.v_px - prev->v_px);
      if (p.floor_mm && prev->floor_mm) mm += Distance(*p.floor_mm, *prev->floor_mm);
    }
    prev = &p;
  }
  if (have_mm) r.path_length_mm = mm;
  return r;
}

Status WritePathCsv(const std::string& path, const std::vector<TrackPoint>& points) {
  std::ostringstream out;  // written whole at the end
  out << "frame,t_s,u_px,v_px,confidence,lost,x_mm,y_mm,heading_rad,sigma_px\n";
  out.precision(10);
  for (const TrackPoint& p : points) {
    out << p.frame << ',' << p.t_s << ',';
    if (p.lost) {
      out << ",,0,1,,,,\n";
      continue;
    }
    out << p.u_px << ',' << p.v_px << ',' << p.confidence << ",0,";
    if (p.floor_mm)
      out << p.floor_mm->x << ',' << p.floor_mm->y;
    else
      out << ',';
    out << ',';
    if (p.heading_rad) out << *p.heading_rad;
    out << ',' << p.sigma_px << '\n';
  }
  return WriteTextFile(path, out.str());
}

Status WritePathTum(const std::string& path, const std::vector<TrackPoint>& points) {
  std::ostringstream out;  // written whole at the end
  out << "# t x y z qx qy qz qw (metres on the floor, or pixels without a floor "
         "calibration)\n";
  out.precision(10);
  double yaw = 0;
  const TrackPoint* prev = nullptr;
  for (const TrackPoint& p : points) {
    if (p.lost) continue;
    const double x = p.floor_mm ? p.floor_mm->x / 1000.0 : p.u_px;
    const double y = p.floor_mm ? p.floor_mm->y / 1000.0 : p.v_px;
    if (p.heading_rad) {
      yaw = *p.heading_rad;
    } else if (prev) {
      const double px = prev->floor_mm ? prev->floor_mm->x / 1000.0 : prev->u_px;
      const double py = prev->floor_mm ? prev->floor_mm->y / 1000.0 : prev->v_px;
      if (std::hypot(x - px, y - py) > 1e-9) yaw = std::atan2(y - py, x - px);
    }
    out << p.t_s << ' ' << x << ' ' << y << " 0 0 0 " << std::sin(yaw / 2) << ' '
        << std::cos(yaw / 2) << '\n';
    prev = &p;
  }
  return WriteTextFile(path, out.str());
}

Result<TruthComparison> CompareWithTruth(const std::vector<TrackPoint>& points,
                                         const std::string& truth_px_csv) {
  Result<CsvTable> t =
      ReadCsvColumns(truth_px_csv, {{"frame"},
                                    {"u_px"},
                                    {"v_px"},
                                    {"visible"},
                                    {"visible_fraction", /*required=*/false}});
  if (!t) return t.error();
  TruthComparison c;
  double sum = 0;
  std::vector<bool> seen(points.size(), false);
  for (std::size_t r = 0; r < t->rows.size(); ++r) {
    Result<std::vector<double>> row = t->Numbers(r, 4);
    if (!row) return row.error();
    const std::vector<double>& v = *row;
    if (v[0] != std::floor(v[0]) || v[0] < 0 || v[0] >= 1e15) {
      return Error{"column 'frame': expected a frame number", truth_px_csv, t->lines[r]};
    }
    const auto frame = static_cast<long long>(v[0]);
    if (frame >= static_cast<long long>(points.size())) {
      return Error{fmt::format("column 'frame': frame {} is past the video's {} frames",
                               frame, points.size()),
                   truth_px_csv, t->lines[r]};
    }
    if (seen[frame]) {
      return Error{fmt::format("column 'frame': frame {} given twice", frame),
                   truth_px_csv, t->lines[r]};
    }
    seen[frame] = true;
    const TrackPoint& p = points[frame];
    double fraction = v[3] != 0 ? 1.0 : 0.0;
    if (v[3] == 0 && t->present[4]) {
      Result<double> f = t->Number(r, 4);
      if (!f) return f.error();
      if (!(*f >= 0 && *f <= 1)) {
        return Error{"column 'visible_fraction': expected 0 to 1", truth_px_csv,
                     t->lines[r]};
      }
      fraction = *f;
    }
    const double e = p.lost ? 0.0 : std::hypot(p.u_px - v[1], p.v_px - v[2]);
    if (fraction == 1.0) {
      ++c.visible;
      if (!p.lost) {
        ++c.tracked_visible;
        sum += e * e;
        c.max_px = std::max(c.max_px, e);
      }
    } else if (fraction > 0) {
      ++c.partly_visible;
      if (!p.lost) {
        ++c.tracked_partly_visible;
        c.max_partly_visible_px = std::max(c.max_partly_visible_px, e);
      }
    } else {
      ++c.hidden;
      if (!p.lost) ++c.tracked_invisible;
    }
  }
  if (c.visible == 0) {
    return Error{"no frame in which the robot is visible: nothing to compare",
                 truth_px_csv};
  }
  c.rms_px = c.tracked_visible ? std::sqrt(sum / c.tracked_visible) : 0.0;
  return c;
}

Result<std::vector<TrackPoint>> ReadPathCsv(const std::string& path) {
  Result<CsvTable> t = ReadCsvColumns(path, {{"frame"},
                                             {"t_s"},
                                             {"u_px"},
                                             {"v_px"},
                                             {"confidence", false},
                                             {"lost"},
                                             {"x_mm"},
                                             {"y_mm"},
                                             {"heading_rad", false},
                                             {"sigma_px", false}});
  if (!t) return t.error();
  std::vector<TrackPoint> out;
  for (std::size_t r = 0; r < t->rows.size(); ++r) {
    std::optional<double> v[10];
    for (std::size_t k = 0; k < 10; ++k) {
      Result<std::optional<double>> x = t->OptionalNumber(r, k);
      if (!x) return x.error();
      v[k] = *x;
    }
    TrackPoint p;
    if (!v[0] || !v[1] || !v[5] || (*v[5] != 0 && *v[5] != 1)) {
      return Error{"columns 'frame', 't_s' and 'lost' (0 or 1) must be given", path,
                   t->lines[r]};
    }
    p.frame = static_cast<long long>(*v[0]);
    p.t_s = *v[1];
    p.lost = *v[5] == 1;
    if (!p.lost) {
      if (!v[2] || !v[3] || !v[6] || !v[7]) {
        return Error{"a tracked row needs u_px, v_px, x_mm and y_mm", path, t->lines[r]};
      }
      p.u_px = *v[2];
      p.v_px = *v[3];
      p.confidence = v[4].value_or(0.0);
      p.floor_mm = Point2d{*v[6], *v[7]};
      p.heading_rad = v[8];
      p.sigma_px = v[9].value_or(0.0);
      if (!(p.sigma_px >= 0)) {
        return Error{"column 'sigma_px': expected a standard error >= 0", path,
                     t->lines[r]};
      }
    } else {
      p.u_px = p.v_px = std::nan("");
    }
    out.push_back(p);
  }
  if (out.empty()) return Error{"no rows after the header", path};
  return out;
}

std::vector<std::optional<Point2d>> FloorPositions(
    const std::vector<TrackPoint>& points) {
  std::vector<std::optional<Point2d>> out;
  out.reserve(points.size());
  for (const TrackPoint& p : points) out.push_back(p.lost ? std::nullopt : p.floor_mm);
  return out;
}

Status WriteTrackFolder(const std::string& dir, const std::vector<TrackPoint>& points) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create the folder: " + ec.message(), dir};
  const std::filesystem::path folder(dir);
  if (Status s = WritePathCsv((folder / "path.csv").string(), points); !s) return s;
  return WritePathTum((folder / "path.tum").string(), points);
}

}  // namespace topocover
