// The robot finder: a circle Hough transform of our own (evidence gathering, after
// Davies): every edge pixel votes, along its gradient direction, for the centres of
// circles of the robot's known radius through it; the accumulator covers only a
// window (around the predicted position, or the whole image); the peak is refined to
// sub-pixel accuracy by a least-squares circle fit to the supporting edge points at
// sub-pixel edge positions; the confidence is the fraction of the circumference that
// supports the circle.
#pragma once

#include "topocover/core/geometry.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>

namespace topocover {

struct CircleHoughOptions {
  // The robot's radius in pixels, and how far the image's radius may differ.
  double radius_px = 10.0;
  double radius_tolerance_px = 2.0;
  // Edge pixels are those whose gradient magnitude (Sobel 3 x 3, on an 8-bit image)
  // is at least this.
  double edge_threshold = 40.0;
  // Detections supported by less than this fraction of the circumference are
  // rejected.
  double min_confidence = 0.5;
  // Detections whose supporting edge points lie farther from the fitted circle than
  // this on average (pixels) are rejected.
  double max_fit_residual_px = 0.45;
  // A tall robot seen from above shows its side towards the image point under the
  // camera: its outline is its top's circle on the half away from that point, its
  // base's circle (smaller, being farther) on the half towards it, and the two
  // circles' common tangents between them. When this image offset (from the top's
  // centre to the base's) is not zero, that outline is fitted: an edge point on the
  // top's far half to the top's circle, one past the base's centre on the near half
  // to the base's circle of radius base_radius_px (0: radius_px) plus the same
  // correction as the top's, the tangents and the top's own edge inside the outline
  // (over the side) left out. The centre found is the top's.
  Point2d base_offset_px{0.0, 0.0};
  double base_radius_px = 0.0;
  // The fit moves the centre only, the radius held at radius_px (for a circle whose
  // radius is known better than a partial outline can measure it).
  bool hold_radius = false;
  // With a reference (below), an edge of the change wider than this (pixels: the
  // step across 3 px either side over the gradient's peak; about 2 for a sharp
  // outline, 5 for one blurred with a 3 px sigma) does not vote: a shadow's soft rim
  // is not an outline. 0: no check.
  double max_edge_width_px = 3.5;

  bool IsValid(std::string* error) const;
};

struct CircleDetection {
  Point2d centre_px;
  double radius_px = 0.0;
  // Fraction of the circumference with a supporting edge, 0..1.
  double confidence = 0.0;
  int support = 0;               // supporting edge points
  double fit_residual_px = 0.0;  // mean distance of the support from the circle
  // The centre's standard error from the fit (its covariance's larger axis), pixels.
  double centre_sigma_px = 0.0;
};

// Finds the best circle in `image` (8-bit, one channel) within `window` (the whole
// image when empty). nullopt when nothing reaches min_confidence.
//
// With a `reference` (8-bit, the image's size: what the scene looks like without
// the circle, e.g. a background model at the frame's light), the edges are those
// of the change, image minus reference, where the image has an edge too: static
// edges (a floor's markings, a disc lying on it) do not vote, nor pull the fit of
// an edge beside them, and an edge of the reference that the circle hides does not
// vote either (the circle's inside is flat there, so the image has no edge).
std::optional<CircleDetection> DetectCircle(const cv::Mat& image,
                                            const CircleHoughOptions& options,
                                            cv::Rect window = {},
                                            const cv::Mat* reference = nullptr);

}  // namespace topocover
