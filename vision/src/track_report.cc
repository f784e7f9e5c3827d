#include "topocover/vision/track_report.h"

#include "topocover/vision/image_file.h"

#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>

namespace topocover {

nlohmann::json TrackSummaryJson(const TrackVideoResult& r, const std::string& video,
                                const std::string& detector,
                                const TruthComparison* truth) {
  nlohmann::json j;
  j["video"] = video;
  j["detector"] = detector;
  j["frames"] = r.frames;
  j["tracked"] = r.tracked;
  j["lost"] = r.lost;
  j["path_length_px"] = r.path_length_px;
  j["path_length_mm"] =
      r.path_length_mm ? nlohmann::json(*r.path_length_mm) : nlohmann::json(nullptr);
  j["headings"] =
      std::count_if(r.points.begin(), r.points.end(),
                    [](const TrackPoint& p) { return p.heading_rad.has_value(); });
  j["partial_outline_frames"] = r.partial;
  j["fps"] = r.processing_fps;
  j["video_fps"] = r.video_fps;
  if (r.damage) j["damage"] = *r.damage;
  if (truth) {
    j["rms_px"] = truth->rms_px;
    j["max_px"] = truth->max_px;
    j["visible"] = truth->visible;
    j["tracked_visible"] = truth->tracked_visible;
    j["hidden"] = truth->hidden;
    j["tracked_while_hidden"] = truth->tracked_invisible;
    j["partly_visible"] = truth->partly_visible;
    j["tracked_partly_visible"] = truth->tracked_partly_visible;
    j["max_partly_visible_px"] = truth->max_partly_visible_px;
  }
  return j;
}

std::string TrackBriefReport(const TrackVideoResult& r, const TruthComparison* truth) {
  std::string out = fmt::format(
      "topocover track: {} frames, {} tracked ({} from part of the outline), {} lost, "
      "{:.0f} frames/s\n",
      r.frames, r.tracked, r.partial, r.lost, r.processing_fps);
  out +=
      fmt::format("  path length {:.1f} px{}\n", r.path_length_px,
                  r.path_length_mm ? fmt::format(", {:.1f} mm", *r.path_length_mm) : "");
  if (truth) {
    out += fmt::format("  against the truth: RMS {:.3f} px, max {:.3f} px\n",
                       truth->rms_px, truth->max_px);
  }
  return out;
}

void DrawTrackedPath(cv::Mat* canvas, const std::vector<TrackPoint>& points,
                     double video_fps) {
  const long long every = std::max<long long>(1, std::lround(video_fps));
  const TrackPoint* prev = nullptr;
  bool gap = false;  // frames were lost since `prev`
  for (const TrackPoint& p : points) {
    if (p.lost) {
      gap = prev != nullptr;
      continue;
    }
    const cv::Point2d at(p.u_px, p.v_px);
    if (prev && gap) {
      // A lost span: where the robot was last and next seen, joined in red.
      const cv::Point2d from(prev->u_px, prev->v_px);
      cv::line(*canvas, from, at, cv::Scalar(0, 0, 230), 2, cv::LINE_AA);
      cv::drawMarker(*canvas, from, cv::Scalar(0, 0, 230), cv::MARKER_TILTED_CROSS, 9, 2);
      cv::drawMarker(*canvas, at, cv::Scalar(0, 0, 230), cv::MARKER_TILTED_CROSS, 9, 2);
    } else if (prev) {
      cv::line(*canvas, cv::Point2d(prev->u_px, prev->v_px), at, cv::Scalar(0, 200, 0), 1,
               cv::LINE_AA);
    }
    if (p.frame % every == 0)
      cv::circle(*canvas, at, 3, cv::Scalar(255, 80, 0), 1, cv::LINE_AA);
    prev = &p;
    gap = false;
  }
}

Status WritePathOverlay(const std::string& png, const std::string& video,
                        const std::string& background, const TrackVideoResult& r) {
  cv::Mat canvas =
      background.empty() ? cv::Mat() : cv::imread(background, cv::IMREAD_COLOR);
  if (!background.empty() && canvas.empty())
    return Error{"cannot read the background image", background};
  if (canvas.empty()) {
    cv::VideoCapture cap(video, cv::CAP_FFMPEG);
    if (!cap.read(canvas) || canvas.empty())
      return Error{"cannot read a first frame to draw the path on", video};
  }
  DrawTrackedPath(&canvas, r.points, r.video_fps);
  if (Status w = WriteImageFile(png, canvas); !w) return w;
  return OkStatus();
}

}  // namespace topocover
