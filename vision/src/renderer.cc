#include "topocover/vision/renderer.h"

#include "topocover/core/csv_table.h"
#include "topocover/core/text_file.h"

#include <fmt/core.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace topocover {

bool RenderOptions::IsValid(std::string* error) const {
  if (!(fps > 0 && fps <= 1000) || !(robot_diameter_mm > 0 && robot_diameter_mm <= 1e4) ||
      !(robot_height_mm >= 0 && robot_height_mm <= 1e4) || blur_samples < 1 ||
      !(noise_sigma >= 0) || !(flicker >= 0 && flicker < 1) || !(occlusion_s >= 0)) {
    if (error)
      *error =
          "render options out of range (fps, diameter, height, blur, noise, flicker, "
          "occlusion)";
    return false;
  }
  if (!(mark_height_mm <= 1e4)) {
    if (error) *error = "the mark's height must be at most 10000 mm";
    return false;
  }
  if (!(brightness_drift >= 0 && brightness_drift < 1)) {
    if (error) *error = "the brightness drift must be in [0, 1)";
    return false;
  }
  if (!(shadow_darkness >= 0 && shadow_darkness < 1) || !(shadow_blur_mm > 0) ||
      !(std::hypot(shadow_offset_mm.x, shadow_offset_mm.y) <= 1e4)) {
    if (error)
      *error = "the shadow: darkness in [0, 1), blur > 0 mm, offset at most 10000 mm";
    return false;
  }
  if (!(arm_s >= 0) || !(arm_width_px > 0 && arm_width_px <= 1e4) || arm_grey < 0 ||
      arm_grey > 255) {
    if (error) *error = "the arm: length >= 0 s, width in (0, 10000] px, grey 0 to 255";
    return false;
  }
  return true;
}

Result<std::vector<TruthPose>> LoadTruthCsv(const std::string& path) {
  Result<CsvTable> t = ReadCsvColumns(
      path, {{"t_s"}, {"x_mm"}, {"y_mm"}, {"theta_rad", /*required=*/false}});
  if (!t) return t.error();
  std::vector<TruthPose> out;
  for (std::size_t r = 0; r < t->rows.size(); ++r) {
    Result<std::vector<double>> v = t->Numbers(r, 3);
    if (!v) return v.error();
    TruthPose p{(*v)[0], (*v)[1], (*v)[2], 0.0};
    if (t->present[3]) {
      Result<double> theta = t->Number(r, 3);
      if (!theta) return theta.error();
      p.theta_rad = *theta;
    }
    if (!out.empty() && p.t_s <= out.back().t_s)
      return Error{"column 't_s': times must increase", path, t->lines[r]};
    out.push_back(p);
  }
  if (out.size() < 2) return Error{"a truth needs at least two poses", path};
  return out;
}

Status WriteTruthCsv(const std::string& path, const std::vector<TruthPose>& truth) {
  std::ostringstream out;  // written whole at the end
  out << "t_s,x_mm,y_mm,theta_rad\n";
  out.precision(10);
  for (const TruthPose& p : truth)
    out << p.t_s << ',' << p.x_mm << ',' << p.y_mm << ',' << p.theta_rad << '\n';
  return WriteTextFile(path, out.str());
}

void DrawFloorShapes(cv::Mat* background, const FloorCalibration& floor,
                     const std::vector<FloorDisc>& discs,
                     const std::vector<FloorWall>& walls, int grey, double wall_mm) {
  DrawFloorShapes(background, floor, discs, walls, cv::Scalar::all(grey), wall_mm);
}

void DrawFloorShapes(cv::Mat* background, const FloorCalibration& floor,
                     const std::vector<FloorDisc>& discs,
                     const std::vector<FloorWall>& walls, const cv::Scalar& bgr,
                     double wall_mm) {
  auto project = [&](const std::vector<Point2d>& pts) {
    std::vector<cv::Point> out;
    for (const Point2d& p : pts) {
      const Point2d px = FloorToImage(floor, p);
      out.emplace_back(cvRound(px.x), cvRound(px.y));
    }
    return out;
  };
  std::vector<std::vector<cv::Point>> polys;
  for (const FloorDisc& d : discs) {
    std::vector<Point2d> ring;
    for (int k = 0; k < 72; ++k) {
      const double a = 2 * std::numbers::pi * k / 72;
      ring.push_back({d.centre_mm.x + d.radius_mm * std::cos(a),
                      d.centre_mm.y + d.radius_mm * std::sin(a)});
    }
    polys.push_back(project(ring));
  }
  for (const FloorWall& w : walls) {
    const double dx = w.b_mm.x - w.a_mm.x, dy = w.b_mm.y - w.a_mm.y,
                 len = std::hypot(dx, dy);
    if (len <= 0) continue;
    const double nx = -dy / len * wall_mm / 2, ny = dx / len * wall_mm / 2;
    std::vector<Point2d> quad;
    const int steps = std::max(1, static_cast<int>(len / 10));
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      quad.push_back({w.a_mm.x + t * dx + nx, w.a_mm.y + t * dy + ny});
    }
    for (int k = steps; k >= 0; --k) {
      const double t = static_cast<double>(k) / steps;
      quad.push_back({w.a_mm.x + t * dx - nx, w.a_mm.y + t * dy - ny});
    }
    polys.push_back(project(quad));
  }
  if (!polys.empty()) cv::fillPoly(*background, polys, bgr, cv::LINE_AA);
}

void DrawArenaShapes(cv::Mat* background, const FloorCalibration& floor,
                     const Arena& arena, int grey) {
  std::vector<FloorDisc> discs;
  std::vector<FloorWall> walls;
  double wall_mm = 0;
  for (const ArenaWall& w : arena.walls) {
    walls.push_back({w.a_mm, w.b_mm});
    wall_mm = std::max(wall_mm, w.thickness_mm);
  }
  for (const ArenaDisc& d : arena.discs) discs.push_back({d.centre_mm, d.radius_mm});
  DrawFloorShapes(background, floor, discs, walls, grey, std::max(wall_mm, 2.0));
}

std::vector<FloorDisc> RandomDistractors(int count, double robot_diameter_mm,
                                         double radius_mm, std::uint64_t seed) {
  cv::RNG rng(seed);
  std::vector<FloorDisc> out;
  for (int k = 0; k < count; ++k) {
    const double r = radius_mm * std::sqrt(rng.uniform(0.0, 1.0));
    const double a = rng.uniform(0.0, 2 * std::numbers::pi);
    out.push_back({{r * std::cos(a), r * std::sin(a)}, 0.5 * robot_diameter_mm});
  }
  return out;
}

Status WriteTruthPixelsCsv(const std::string& path,
                           const std::vector<TruthPixel>& truth) {
  std::ostringstream out;  // written whole at the end
  out << "frame,t_s,u_px,v_px,visible,visible_fraction\n";
  out.precision(10);
  for (const TruthPixel& p : truth) {
    out << p.frame << ',' << p.t_s << ',' << p.u_px << ',' << p.v_px << ','
        << (p.visible ? 1 : 0) << ',' << p.visible_fraction << '\n';
  }
  return WriteTextFile(path, out.str());
}

TruthPose TruthAt(const std::vector<TruthPose>& truth, double t) {
  if (t <= truth.front().t_s) return truth.front();
  if (t >= truth.back().t_s) return truth.back();
  const auto it =
      std::upper_bound(truth.begin(), truth.end(), t,
                       [](double v, const TruthPose& p) { return v < p.t_s; });
  const TruthPose& b = *it;
  const TruthPose& a = *(it - 1);
  const double k = (t - a.t_s) / (b.t_s - a.t_s);
  return {
      t, a.x_mm + k * (b.x_mm - a.x_mm), a.y_mm + k * (b.y_mm - a.y_mm),
      a.theta_rad + k * std::remainder(b.theta_rad - a.theta_rad, 2 * std::numbers::pi)};
}

namespace {

// The pixels of 72 points round a disc of radius r around (cx, cy) at height z.
std::vector<Point2d> RingPoints(const FloorCalibration& floor, double cx, double cy,
                                double r, double z) {
  std::vector<Point2d> pts;
  for (int k = 0; k < 72; ++k) {
    const double a = 2 * std::numbers::pi * k / 72;
    pts.push_back(FloorToImage(floor, {cx + r * std::cos(a), cy + r * std::sin(a)}, z));
  }
  return pts;
}

// Draws the robot into `canvas` at `scale` times the image's resolution: a cylinder
// of its diameter and height, its visible side (the hull of its bottom and top
// outlines as the camera sees them) in `side_grey`, its top in `robot_grey` with the
// mark towards its heading (at the mark's height).
void DrawRobotAt(cv::Mat& canvas, int scale, const FloorCalibration& floor,
                 const TruthPose& p, const RenderOptions& o, cv::Point origin) {
  auto ring = [&](double cx, double cy, double r, double z) {
    std::vector<cv::Point> pts;
    for (const Point2d& px : RingPoints(floor, cx, cy, r, z)) {
      pts.emplace_back(cvRound((px.x - origin.x) * scale + (scale - 1) / 2.0),
                       cvRound((px.y - origin.y) * scale + (scale - 1) / 2.0));
    }
    return pts;
  };
  const double r = 0.5 * o.robot_diameter_mm, h = o.robot_height_mm;
  if (h > 0) {
    std::vector<cv::Point> both = ring(p.x_mm, p.y_mm, r, 0.0), hull;
    const std::vector<cv::Point> top = ring(p.x_mm, p.y_mm, r, h);
    both.insert(both.end(), top.begin(), top.end());
    cv::convexHull(both, hull);
    cv::fillConvexPoly(canvas, hull, cv::Scalar::all(o.side_grey), cv::LINE_8);
  }
  cv::fillPoly(canvas, std::vector<std::vector<cv::Point>>{ring(p.x_mm, p.y_mm, r, h)},
               cv::Scalar::all(o.robot_grey), cv::LINE_8);
  const double mark_h = o.mark_height_mm >= 0 ? o.mark_height_mm : h;
  cv::fillPoly(canvas,
               std::vector<std::vector<cv::Point>>{
                   ring(p.x_mm + 0.45 * r * std::cos(p.theta_rad),
                        p.y_mm + 0.45 * r * std::sin(p.theta_rad), 0.22 * r, mark_h)},
               cv::Scalar::all(o.mark_grey), cv::LINE_8);
}

// How far from the top's centre, in pixels, the drawn robot reaches.
double ImageRadiusHint(const FloorCalibration& floor, const TruthPose& p,
                       const RenderOptions& o) {
  const double h = o.robot_height_mm;
  const Point2d c = FloorToImage(floor, {p.x_mm, p.y_mm}, h);
  const Point2d e = FloorToImage(floor, {p.x_mm + 0.5 * o.robot_diameter_mm, p.y_mm}, h);
  const Point2d base = FloorToImage(floor, {p.x_mm, p.y_mm}, 0.0);
  return Distance(c, e) + Distance(c, base);
}

// The image outline of a disc of radius r around (cx, cy) at height z, 72 points.
std::vector<cv::Point2f> RingAt(const FloorCalibration& floor, double cx, double cy,
                                double r, double z) {
  std::vector<cv::Point2f> pts;
  for (const Point2d& px : RingPoints(floor, cx, cy, r, z))
    pts.emplace_back(static_cast<float>(px.x), static_cast<float>(px.y));
  return pts;
}

// Points in 1/16 pixel, for OpenCV's fills with shift 4.
std::vector<cv::Point> Fixed(const std::vector<cv::Point2f>& pts, cv::Point2f offset) {
  std::vector<cv::Point> out;
  for (const cv::Point2f& p : pts)
    out.emplace_back(cvRound((p.x - offset.x) * 16), cvRound((p.y - offset.y) * 16));
  return out;
}

// Darkens `base` (the frame's floor, 32-bit float BGR) under the robot's shadow at
// pose p: the hull of its base's disc and that disc moved by the offset, blurred.
void DrawShadow(cv::Mat* base, const FloorCalibration& floor, const TruthPose& p,
                const RenderOptions& o) {
  const double r = 0.5 * o.robot_diameter_mm;
  std::vector<cv::Point2f> both = RingAt(floor, p.x_mm, p.y_mm, r, 0.0), hull;
  const std::vector<cv::Point2f> moved =
      RingAt(floor, p.x_mm + o.shadow_offset_mm.x, p.y_mm + o.shadow_offset_mm.y, r, 0.0);
  both.insert(both.end(), moved.begin(), moved.end());
  cv::convexHull(both, hull);
  const double px_per_mm = Distance(FloorToImage(floor, {p.x_mm, p.y_mm}),
                                    FloorToImage(floor, {p.x_mm + 1, p.y_mm}));
  const double sigma = std::max(0.3, o.shadow_blur_mm * px_per_mm);
  const int grow = static_cast<int>(std::ceil(4 * sigma)) + 2;
  const cv::Rect roi =
      (cv::boundingRect(hull) + cv::Size(2 * grow, 2 * grow) - cv::Point(grow, grow)) &
      cv::Rect(0, 0, base->cols, base->rows);
  if (roi.area() == 0) return;
  cv::Mat mask(roi.size(), CV_8U, cv::Scalar(0)), soft;
  cv::fillConvexPoly(mask, Fixed(hull, cv::Point2f(roi.x, roi.y)), cv::Scalar(255),
                     cv::LINE_AA, 4);
  mask.convertTo(soft, CV_32F, o.shadow_darkness / 255.0);
  cv::GaussianBlur(soft, soft, cv::Size(0, 0), sigma);
  cv::Mat factor;
  cv::subtract(cv::Scalar(1.0), soft, factor);
  cv::Mat factor3;
  cv::merge(std::vector<cv::Mat>{factor, factor, factor}, factor3);
  cv::Mat part = (*base)(roi);
  cv::multiply(part, factor3, part);
}

// The arm's outline in the image at time t (empty when it is not in view): a band
// arm_width_px wide from beyond the left edge to its tip, rounded there.
std::vector<cv::Point2f> ArmAt(double t, const std::vector<TruthPose>& truth,
                               const FloorCalibration& floor, const RenderOptions& o) {
  if (o.arm_s <= 0 || t < o.arm_start_s || t >= o.arm_start_s + o.arm_s) return {};
  const double u = (t - o.arm_start_s) / o.arm_s;
  const double reach = std::min({1.0, u / 0.35, (1 - u) / 0.35});
  const TruthPose mid = TruthAt(truth, o.arm_start_s + 0.5 * o.arm_s);
  const Point2d target = FloorToImage(floor, {mid.x_mm, mid.y_mm}, o.robot_height_mm);
  const double r_px = Distance(
      target, FloorToImage(floor, {mid.x_mm + 0.5 * o.robot_diameter_mm, mid.y_mm},
                           o.robot_height_mm));
  const Point2d root{-o.arm_width_px, target.y};
  const double dx = target.x - root.x, dy = target.y - root.y, len = std::hypot(dx, dy);
  if (len < 1e-9) return {};
  const double ux = dx / len, uy = dy / len, w = 0.5 * o.arm_width_px;
  const double to = reach * (len + 1.5 * r_px);
  const Point2d tip{root.x + to * ux, root.y + to * uy};
  std::vector<cv::Point2f> out{
      {static_cast<float>(root.x - w * uy), static_cast<float>(root.y + w * ux)}};
  const double a0 = std::atan2(ux, -uy);  // from the left side round the tip
  for (int k = 0; k <= 24; ++k) {
    const double a = a0 - std::numbers::pi * k / 24;
    out.emplace_back(static_cast<float>(tip.x + w * std::cos(a)),
                     static_cast<float>(tip.y + w * std::sin(a)));
  }
  out.emplace_back(static_cast<float>(root.x + w * uy),
                   static_cast<float>(root.y - w * ux));
  return out;
}

// The fraction of the top's outline's area not under any of `covers`.
double VisibleFraction(const std::vector<cv::Point2f>& top,
                       const std::vector<std::vector<cv::Point2f>>& covers) {
  const cv::Rect box = cv::boundingRect(top) + cv::Size(2, 2) - cv::Point(1, 1);
  cv::Mat mask(box.size(), CV_8U, cv::Scalar(0)),
      hidden(box.size(), CV_8U, cv::Scalar(0));
  const cv::Point2f at(box.x, box.y);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{Fixed(top, at)}, cv::Scalar(255),
               cv::LINE_8, 4);
  const int all = cv::countNonZero(mask);
  if (all == 0) return 1.0;
  for (const std::vector<cv::Point2f>& c : covers) {
    if (!c.empty())
      cv::fillPoly(hidden, std::vector<std::vector<cv::Point>>{Fixed(c, at)},
                   cv::Scalar(255), cv::LINE_8, 4);
  }
  cv::Mat seen;
  cv::bitwise_and(mask, ~hidden, seen);
  return static_cast<double>(cv::countNonZero(seen)) / all;
}

}  // namespace

Result<RenderSummary> RenderVideo(const std::vector<TruthPose>& truth,
                                  const FloorCalibration& floor,
                                  const cv::Mat& background, const RenderOptions& o,
                                  const std::string& out) {
  std::string why;
  if (!o.IsValid(&why)) return Error{why, "render"};
  if (truth.size() < 2) return Error{"a truth needs at least two poses", ""};
  if (background.empty() || background.type() != CV_8UC3) {
    return Error{"the background must be an 8-bit colour image", ""};
  }
  if (Status s = CheckImageSize(floor.camera, background.cols, background.rows,
                                "background", "");
      !s) {
    return s.error();
  }
  const bool sequence = out.find('%') != std::string::npos;
  cv::VideoWriter writer;
  if (!sequence) {
    writer.open(out, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o.fps,
                background.size(), true);
    if (!writer.isOpened()) return Error{"cannot open the video for writing", out};
  }
  cv::RNG rng(o.seed);
  // The robot is drawn 4 times finer in a patch around it and averaged down (anti-
  // aliasing); the rest of the frame is the background.
  const int scale = 4;
  cv::Mat bg_f;
  background.convertTo(bg_f, CV_32FC3);
  RenderSummary s;
  const double duration = truth.back().t_s - truth.front().t_s;
  if (!(duration * o.fps < 1e7)) {
    return Error{fmt::format("the truth spans {:g} s: more than 10 million frames at "
                             "this frame rate",
                             duration),
                 ""};
  }
  const long long frames = static_cast<long long>(std::floor(duration * o.fps)) + 1;
  cv::Mat acc, base_f, base, canvas, small, frame, noise_img(background.size(), CV_32FC3);
  const cv::Rect full(0, 0, background.cols, background.rows);
  for (long long k = 0; k < frames; ++k) {
    const double t = truth.front().t_s + k / o.fps;
    const TruthPose p = TruthAt(truth, t);
    // The floor this frame: the background, darkened under the robot's shadow.
    const cv::Mat* floor_f = &bg_f;
    base = background;
    if (o.shadow_darkness > 0) {
      bg_f.copyTo(base_f);
      DrawShadow(&base_f, floor, p, o);
      base_f.convertTo(base, CV_8UC3);
      floor_f = &base_f;
    }
    floor_f->copyTo(acc);
    for (int b = 0; b < o.blur_samples; ++b) {
      const double tb = o.blur_samples == 1 ? t
                                            : t - o.exposure_s / 2 +
                                                  o.exposure_s * b / (o.blur_samples - 1);
      const TruthPose pb = TruthAt(truth, tb);
      const Point2d c = FloorToImage(floor, {pb.x_mm, pb.y_mm}, o.robot_height_mm);
      const int half =
          static_cast<int>(std::ceil(1.5 * ImageRadiusHint(floor, pb, o))) + 2;
      const cv::Rect patch =
          cv::Rect(cvRound(c.x) - half, cvRound(c.y) - half, 2 * half + 1, 2 * half + 1) &
          full;
      if (patch.area() == 0) continue;
      cv::resize(base(patch), canvas, patch.size() * scale, 0, 0, cv::INTER_NEAREST);
      DrawRobotAt(canvas, scale, floor, pb, o, patch.tl());
      cv::resize(canvas, small, patch.size(), 0, 0, cv::INTER_AREA);
      cv::Mat small_f;
      small.convertTo(small_f, CV_32FC3);
      // Blend: this sub-frame's patch replaces the floor's share of it.
      acc(patch) += (small_f - (*floor_f)(patch)) * (1.0 / o.blur_samples);
    }
    // The truth in pixels: the top's centre, what a tracker sees.
    const Point2d px = FloorToImage(floor, {p.x_mm, p.y_mm}, o.robot_height_mm);
    std::vector<std::vector<cv::Point2f>> covers;
    if (o.occlusion_s > 0 && t >= o.occlusion_start_s &&
        t < o.occlusion_start_s + o.occlusion_s) {
      const int half = static_cast<int>(3 * ImageRadiusHint(floor, p, o));
      const cv::Rect square(cvRound(px.x) - half, cvRound(px.y) - half, 2 * half,
                            2 * half);
      cv::rectangle(acc, square, cv::Scalar::all(120), cv::FILLED);
      covers.push_back({cv::Point2f(square.x, square.y),
                        cv::Point2f(square.x + square.width, square.y),
                        cv::Point2f(square.x + square.width, square.y + square.height),
                        cv::Point2f(square.x, square.y + square.height)});
    }
    if (std::vector<cv::Point2f> arm = ArmAt(t, truth, floor, o); !arm.empty()) {
      cv::fillPoly(acc, std::vector<std::vector<cv::Point>>{Fixed(arm, {0, 0})},
                   cv::Scalar::all(o.arm_grey), cv::LINE_AA, 4);
      covers.push_back(std::move(arm));
    }
    const double light =
        (1.0 + o.flicker * std::sin(2 * std::numbers::pi * 5.0 * t)) *
        (1.0 -
         o.brightness_drift * (duration > 0 ? (t - truth.front().t_s) / duration : 0.0));
    acc *= light;
    if (o.noise_sigma > 0) {
      rng.fill(noise_img, cv::RNG::NORMAL, 0.0, o.noise_sigma);
      acc += noise_img;
    }
    acc.convertTo(frame, CV_8UC3);
    if (sequence) {
      char name[4096];
      std::snprintf(name, sizeof name, out.c_str(), static_cast<int>(k));
      if (!cv::imwrite(name, frame)) return Error{"cannot write frame", name};
    } else {
      writer.write(frame);
    }
    const double seen =
        covers.empty()
            ? 1.0
            : VisibleFraction(RingAt(floor, p.x_mm, p.y_mm, 0.5 * o.robot_diameter_mm,
                                     o.robot_height_mm),
                              covers);
    s.truth_px.push_back({k, t, px.x, px.y, seen, seen >= 0.999});
  }
  s.frames = frames;
  return s;
}

}  // namespace topocover
