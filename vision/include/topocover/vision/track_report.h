// What `topocover track` reports of a tracked video: the summary (JSON and a brief
// text), and the tracked path drawn over the background.
#pragma once

#include "topocover/core/error.h"
#include "topocover/vision/track_video.h"

#include <nlohmann/json.hpp>

#include <string>

namespace topocover {

// frames, tracked, lost, path lengths, headings, partial_outline_frames, fps,
// video_fps, damage (where the video ended early) and, against a truth, its errors
// (docs/vision.md).
nlohmann::json TrackSummaryJson(const TrackVideoResult& result, const std::string& video,
                                const std::string& detector,
                                const TruthComparison* truth);
std::string TrackBriefReport(const TrackVideoResult& result,
                             const TruthComparison* truth);

// A PNG of the path over the background image (or, when `background` is empty, the
// video's first frame): tracked frames joined in green, the detection's centre
// circled in red once a second. Errors name the file that cannot be read or written.
Status WritePathOverlay(const std::string& png, const std::string& video,
                        const std::string& background, const TrackVideoResult& result);

}  // namespace topocover
