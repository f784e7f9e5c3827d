// What `topocover track` reports of a tracked video: the summary (JSON and a brief
// text), and the tracked path drawn over the background.
#pragma once

#include "topocover/core/error.h"
#include "topocover/vision/track_video.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace topocover {

// frames, tracked, lost, path lengths, headings, partial_outline_frames, fps,
// video_fps, damage (where the video ended early) and, against a truth, its errors
// (docs/vision.md).
nlohmann::json TrackSummaryJson(const TrackVideoResult& result, const std::string& video,
                                const std::string& detector,
                                const TruthComparison* truth);
std::string TrackBriefReport(const TrackVideoResult& result,
                             const TruthComparison* truth);

// The tracked path drawn over an image of the video (BGR): tracked frames joined in
// green, the detection's centre circled in blue once a second, each lost span (from
// where the robot was last seen to where it was seen again) a red line between red
// crosses.
void DrawTrackedPath(cv::Mat* canvas, const std::vector<TrackPoint>& points,
                     double video_fps);

// A PNG of the path over the background image (or, when `background` is empty, the
// video's first frame), drawn by DrawTrackedPath. Errors name the file that cannot be
// read or written.
Status WritePathOverlay(const std::string& png, const std::string& video,
                        const std::string& background, const TrackVideoResult& result);

}  // namespace topocover
