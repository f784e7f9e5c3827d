// The evaluation's report.html (docs/evaluation.md, "The report"): one offline page
// to judge a trial and its measurement by. Its numbers are metrics.json's, each in an
// element naming its key; its images are the files written beside it, inlined.
#pragma once

#include "topocover/evaluation/evaluate_trial.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <string>

namespace topocover {

// The pictures of the trial (BGR), as written beside the page.
struct EvaluationImages {
  cv::Mat frame_overlay;  // a frame of the video, the arena and the tracked path
  cv::Mat heat_map;       // the floor: passes, and the coverable floor left uncovered
  cv::Mat path_composite, appearance_composite, disagreement;
};

// `metrics`: the evaluation's metrics.json (TrialEvaluation::ToJson).
std::string EvaluationReportHtml(const TrialEvaluation& e, const nlohmann::json& metrics,
                                 const EvaluationImages& images);

// The legends of the images (shared by the page and the docs' wording).
// The floor's heat map: passes 1 to 8 and more on viridis, the coverable floor left
// uncovered red, free floor the body cannot reach light grey, walls and the outside
// dark grey; a scale bar in mm.
cv::Mat HeatMapImage(const cv::Mat& passes, const ArenaRaster& raster);
// A scale bar (a round length near a fifth of the width) in the image's lower left.
void DrawScaleBar(cv::Mat* image, double mm_per_px);

}  // namespace topocover
