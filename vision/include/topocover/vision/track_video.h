// The whole tracking job over a video file or an image sequence: background model,
// tracker (or OpenCV's HoughCircles on every frame, the baseline), path lengths,
// and the outputs (CSV, TUM trajectory). Streaming: memory does not grow with the
// video's length beyond the path itself.
#pragma once

#include "topocover/calibration/floor.h"
#include "topocover/core/error.h"
#include "topocover/vision/tracker.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace topocover {

enum class Detector { kTopocover, kOpenCv };

// One frame of the tracking pass as TrackVideoOptions::on_frame sees it (valid during
// the call).
struct TrackFrame {
  cv::Mat grey;        // the frame's full-range luma
  cv::Mat background;  // the background model's (8-bit grey)
  // The frame's chroma planes (Cb, Cr) in full range at the video's own chroma
  // resolution (subsampled for 4:2:0 and 4:2:2 video, the frame's size for image
  // sequences), and the background model's at the same resolution; empty where the
  // video has no colour.
  cv::Mat cb, cr, background_cb, background_cr;
};

struct TrackVideoOptions {
  TrackerOptions tracker;
  Detector detector = Detector::kTopocover;
  // A background image (the video's size; its grey, and its colour for on_frame's
  // chroma); empty = the median of `background_samples` frames spread over the video
  // (a first pass).
  std::string background_path;
  int background_samples = 25;
  // Frame rate of an image sequence (a path with '*'); video files give their own.
  double sequence_fps = 15.0;
  // Path smoothing: a centred moving average over this many tracked frames (odd;
  // 1 = none), within runs of consecutive tracked frames; applied to the path
  // lengths and the positions written.
  int smoothing_frames = 1;
  // An overlay video (MJPG AVI at the video's frame rate) of every frame with the
  // detection drawn: the circle, the centre, the heading from the mark, "lost" when
  // lost. Empty = none.
  std::string overlay_video_path;
  // Called about every 0.25 s with (frames done, frames in total or 0, seconds).
  std::function<void(long long, long long, double)> progress;
  // Called for every frame of the tracking pass with the frame (its luma and chroma,
  // the background model's) and its track point: work that needs every frame (an
  // appearance composite) without decoding the video again. With it set, the
  // background model is built in colour too.
  std::function<void(const TrackFrame&, const TrackPoint&)> on_frame;

  bool IsValid(std::string* error) const;
};

struct TrackVideoResult {
  std::vector<TrackPoint> points;
  long long frames = 0, tracked = 0, lost = 0;
  // Tracked frames in which only part of the outline was seen (confidence below the
  // tracker's min_confidence): where a user should look (path.csv has each frame's).
  long long partial = 0;
  double video_fps = 0.0;       // the container's (or the sequence's) frame rate
  double processing_fps = 0.0;  // frames tracked per second of wall time
  double path_length_px = 0.0;
  std::optional<double> path_length_mm;
  // Set when the video ended before its stated length (truncated or damaged):
  // the points up to there are kept.
  std::optional<std::string> damage;
  // The background model used (8-bit grey), for composites.
  cv::Mat background;
};

Result<TrackVideoResult> TrackVideo(const std::string& path,
                                    const FloorCalibration* floor,
                                    const TrackVideoOptions& options);

// path.csv: frame,t_s,u_px,v_px,confidence,lost,x_mm,y_mm,heading_rad,sigma_px
// (heading_rad empty without a mark; sigma_px the centre's standard error).
Status WritePathCsv(const std::string& path, const std::vector<TrackPoint>& points);
// Reads path.csv by column name (frame, t_s, u_px, v_px, lost, x_mm, y_mm required;
// confidence, heading_rad and sigma_px optional; others ignored). A tracked row (lost 0)
// must have its pixel and floor positions. Errors name the file, line and column.
Result<std::vector<TrackPoint>> ReadPathCsv(const std::string& path);
// The floor positions of a path, nullopt where the robot was lost.
std::vector<std::optional<Point2d>> FloorPositions(const std::vector<TrackPoint>& points);
// DIR/path.csv and DIR/path.tum; DIR is created if missing.
Status WriteTrackFolder(const std::string& dir, const std::vector<TrackPoint>& points);
// TUM: "t x y z qx qy qz qw" per tracked frame, metres on the floor (pixels when
// there is no floor calibration), z = 0, the yaw from the mark where read, else from
// the motion.
Status WritePathTum(const std::string& path, const std::vector<TrackPoint>& points);

struct TruthComparison {
  // Frames in which the robot's top is wholly in view, and those of them tracked.
  long long visible = 0, tracked_visible = 0;
  // Frames in which none of it is in view (under an occluder or an arm), and those
  // of them tracked all the same (they should be marked lost).
  long long hidden = 0, tracked_invisible = 0;
  // Frames in which part of it is in view, and those tracked.
  long long partly_visible = 0, tracked_partly_visible = 0;
  // The centre's error over the tracked wholly visible frames (RMS and largest), and
  // the largest over the tracked partly visible ones.
  double rms_px = 0.0, max_px = 0.0, max_partly_visible_px = 0.0;
};
// Against the renderer's truth in pixels (columns frame, u_px, v_px, visible by
// name; visible_fraction, where given, sorts the frames that are not wholly
// visible into partly visible and hidden). A frame past the video, a frame given
// twice, or a truth in which the robot is never visible is an error.
Result<TruthComparison> CompareWithTruth(const std::vector<TrackPoint>& points,
                                         const std::string& truth_px_csv);

}  // namespace topocover
