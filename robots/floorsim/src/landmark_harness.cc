#include "topocover/floorsim/landmark_harness.h"

#include "topocover/floorsim/floor_robot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace topocover::floorsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

void AddBox(FloorWorld* w, double x0, double y0, double x1, double y1) {
  w->walls.push_back({{x0, y0}, {x1, y0}});
  w->walls.push_back({{x1, y0}, {x1, y1}});
  w->walls.push_back({{x1, y1}, {x0, y1}});
  w->walls.push_back({{x0, y1}, {x0, y0}});
}

LandmarkSituation Situation(std::string name, std::string kind, double lateral) {
  LandmarkSituation s;
  s.name = std::move(name);
  s.kind = std::move(kind);
  s.lateral_mm = lateral;
  return s;
}

}  // namespace

bool LandmarkHarnessOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error) *error = "landmarks: " + why;
    return false;
  };
  if (!(body_diameter_mm >= 10 && body_diameter_mm <= 500))
    return fail("the body's diameter must be in [10, 500] mm");
  if (!(strip_step_mm > 0 && strip_step_mm <= 2 * body_diameter_mm))
    return fail("the strip step must be in (0, twice the body] mm");
  if (!(station_mm >= 0.5 && station_mm <= 50))
    return fail("the station spacing must be in [0.5, 50] mm");
  if (!(match_tolerance_mm > 0 && match_tolerance_mm <= 500))
    return fail("the match tolerance must be in (0, 500] mm");
  if (!(merge_mm >= 0 && merge_mm <= 200))
    return fail("the merge length must be in [0, 200] mm");
  if (!(cell_mm >= 0.5 && cell_mm <= 20))
    return fail("the lane's cells must be 0.5 to 20 mm");
  if (!(free_margin_mm >= 0 && free_margin_mm <= 500))
    return fail("the free margin must be in [0, 500] mm");
  if (runs < 1 || runs > 10000) return fail("the runs must be 1 to 10000");
  return true;
}

std::vector<LandmarkSituation> CanonicalSituations(const LandmarkHarnessOptions& o) {
  const double r = 0.5 * o.body_diameter_mm;
  const double lane = r + o.strip_step_mm;
  const double k = o.body_diameter_mm / 55.0;  // the scenes are drawn for a Khepera
  std::vector<LandmarkSituation> out;
  // Within the lane: near the body, mid-lane, at its far edge.
  const std::vector<double> laterals = {r + 0.25 * o.strip_step_mm,
                                        r + 0.6 * o.strip_step_mm, lane - 3 * k};
  for (double y0 : laterals) {
    {
      LandmarkSituation s =
          Situation(fmt::format("edges of a box {:.0f} mm beside", y0), "edge", y0);
      AddBox(&s.world, 400 * k, y0, 700 * k, y0 + 100 * k);
      s.events = {{400 * k, true}, {700 * k, false}};
      out.push_back(s);
    }
    for (double w : {60 * k, 120 * k, 250 * k}) {
      LandmarkSituation s = Situation(
          fmt::format("doorway {:.0f} mm wide, {:.0f} mm beside", w, y0), "doorway", y0);
      s.world.walls.push_back({{-300 * k, y0}, {450 * k, y0}});
      s.world.walls.push_back({{450 * k + w, y0}, {1300 * k, y0}});
      s.events = {{450 * k, false}, {450 * k + w, true}};
      out.push_back(s);
    }
    {
      LandmarkSituation s = Situation(fmt::format("convex corner {:.0f} mm beside", y0),
                                      "convex-corner", y0);
      s.world.walls.push_back({{-300 * k, y0}, {500 * k, y0}});
      s.world.walls.push_back({{500 * k, y0}, {500 * k, y0 + 300 * k}});
      s.events = {{500 * k, false}};
      out.push_back(s);
    }
    {
      LandmarkSituation s = Situation(fmt::format("concave corner {:.0f} mm beside", y0),
                                      "concave-corner", y0);
      s.world.walls.push_back({{500 * k, y0 + 300 * k}, {500 * k, y0}});
      s.world.walls.push_back({{500 * k, y0}, {1300 * k, y0}});
      s.events = {{500 * k, true}};
      out.push_back(s);
    }
    for (double pr : {10 * k, 20 * k}) {
      LandmarkSituation s = Situation(
          fmt::format("post {:.0f} mm across, {:.0f} mm beside", 2 * pr, y0), "post", y0);
      const double cy = y0 + pr;
      s.world.discs.push_back({{600 * k, cy}, pr});
      // The stretch of the strip beside which the post has a point within the lane.
      const double half =
          cy <= lane ? pr : std::sqrt(pr * pr - (cy - lane) * (cy - lane));
      s.events = {{600 * k - half, true}, {600 * k + half, false}};
      out.push_back(s);
    }
  }
  // An oblique wall coming within reach: from beyond the lane down to a quarter strip
  // from the body; in the lane from where it crosses the lane's edge to its end.
  for (double angle : {15.0, 30.0, 45.0}) {
    const double y_end = r + 0.25 * o.strip_step_mm, y_start = lane + 50 * k;
    LandmarkSituation s =
        Situation(fmt::format("oblique wall at {:.0f} degrees", angle), "oblique", y_end);
    const double t = std::tan(angle * kDeg);
    const Point2d a{400 * k, y_start}, b{400 * k + (y_start - y_end) / t, y_end};
    s.world.walls.push_back({a, b});
    s.events = {{400 * k + (y_start - lane) / t, true}, {b.x, false}};
    out.push_back(s);
  }
  // Nothing within the lane: a wall just beyond it, and farther.
  for (double y0 : {lane + 15 * k, lane + 60 * k}) {
    LandmarkSituation s =
        Situation(fmt::format("wall {:.0f} mm beside, beyond the lane", y0), "clear", y0);
    s.world.walls.push_back({{-300 * k, y0}, {1300 * k, y0}});
    out.push_back(s);
  }
  for (LandmarkSituation& s : out) s.length_mm = 1000 * k;
  // The strip's end against a wall across it, square and oblique: the robot drives
  // until its body is 2 mm from it; the truth is where the wall crosses the strip.
  for (double angle : {90.0, 60.0, 45.0}) {
    LandmarkSituation s =
        Situation(fmt::format("strip end at a wall at {:.0f} degrees", angle), "end", 0);
    const double a = angle * kDeg, wall_x = 600 * k;
    s.world.walls.push_back({{wall_x - 400 * k * std::cos(a), -400 * k * std::sin(a)},
                             {wall_x + 400 * k * std::cos(a), 400 * k * std::sin(a)}});
    s.end_wall_mm = wall_x;
    s.length_mm = wall_x - r / std::sin(a) - 2;
    out.push_back(s);
  }
  return out;
}

LaneOccupancy::LaneOccupancy(const LandmarkHarnessOptions& o, double length)
    : options_(o),
      length_(length),
      lane_(0.5 * o.body_diameter_mm + o.strip_step_mm),
      cell_(o.cell_mm),
      columns_(std::max(1, static_cast<int>(std::ceil(length / o.cell_mm)))),
      rows_(std::max(1, static_cast<int>(std::ceil(lane_ / o.cell_mm)))),
      hits_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0),
      free_(hits_.size(), 0) {}

void LaneOccupancy::AddRay(double x0, double angle, std::optional<double> distance,
                           double max_range) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  if (dy <= 1e-9) return;  // the lane lies to the left
  if (!distance && !options_.no_return_is_free) return;
  // Where the ray leaves the lane's band, or the strip's extent.
  double t_end = std::min(distance.value_or(max_range), lane_ / dy);
  if (dx > 1e-9) t_end = std::min(t_end, (length_ - x0) / dx);
  if (dx < -1e-9) t_end = std::min(t_end, -x0 / dx);
  // Free: the cells crossed short of what it saw by the margin, sampled at half a
  // cell.
  int last = -1;
  const double step = 0.5 * cell_;
  const bool hit_inside = distance && *distance <= t_end;
  const double free_to =
      distance ? std::min(t_end, *distance - options_.free_margin_mm) : t_end;
  for (double t = 0; t < free_to; t += step) {
    const int c = static_cast<int>((x0 + t * dx) / cell_),
              row = static_cast<int>(t * dy / cell_);
    if (c < 0 || c >= columns_ || row >= rows_) continue;
    const int id = c * rows_ + row;
    if (id != last) ++free_[static_cast<std::size_t>(id)];
    last = id;
  }
  if (!hit_inside) return;
  const double hx = x0 + *distance * dx, hy = *distance * dy;
  if (hx < 0 || hx >= length_ || hy <= 0 || hy > lane_) return;
  const int c = std::min(columns_ - 1, static_cast<int>(hx / cell_));
  const int row = std::min(rows_ - 1, static_cast<int>(hy / cell_));
  ++hits_[Cell(c, row)];
}

std::vector<LaneEvent> LaneOccupancy::Events() const {
  // Per column: blocked (1), free (0), or unseen (-1: no reading crossed it), which
  // takes the state of the nearest seen column before it (after it, at the start).
  std::vector<int> state(static_cast<std::size_t>(columns_), -1);
  for (int c = 0; c < columns_; ++c) {
    for (int row = 0; row < rows_; ++row) {
      const std::size_t id = Cell(c, row);
      int& st = state[static_cast<std::size_t>(c)];
      if (hits_[id] > free_[id])
        st = 1;
      else if ((hits_[id] > 0 || free_[id] > 0) && st < 0)
        st = 0;
    }
  }
  const auto first_seen =
      std::find_if(state.begin(), state.end(), [](int v) { return v >= 0; });
  if (first_seen == state.end()) return {};
  int previous = *first_seen;
  std::vector<char> blocked(static_cast<std::size_t>(columns_), 0);
  for (int c = 0; c < columns_; ++c) {
    if (state[static_cast<std::size_t>(c)] >= 0)
      previous = state[static_cast<std::size_t>(c)];
    blocked[static_cast<std::size_t>(c)] = static_cast<char>(previous);
  }
  // Short free gaps between blocked stretches close.
  const int gap = static_cast<int>(std::lround(options_.merge_mm / cell_));
  int last_blocked = -1;
  for (int c = 0; c < columns_; ++c) {
    if (!blocked[static_cast<std::size_t>(c)]) continue;
    if (last_blocked >= 0 && c - last_blocked - 1 > 0 && c - last_blocked - 1 < gap)
      std::fill(blocked.begin() + last_blocked + 1, blocked.begin() + c, 1);
    last_blocked = c;
  }
  // Within a station of the strip's ends the lane is seen from one side only (the
  // readings there fall past the end): no event is taken there.
  std::vector<LaneEvent> events;
  for (int c = 1; c < columns_; ++c) {
    const double at = c * cell_;
    if (at < options_.station_mm || at > length_ - options_.station_mm) continue;
    if (blocked[static_cast<std::size_t>(c)] != blocked[static_cast<std::size_t>(c - 1)])
      events.push_back({at, blocked[static_cast<std::size_t>(c)] != 0});
  }
  return events;
}

LandmarkReport RunLandmarkHarness(
    const std::vector<LandmarkSituation>& situations,
    const std::function<std::unique_ptr<RangeSensorModel>()>& make_sensor,
    const std::string& sensor_name, const LandmarkHarnessOptions& o) {
  LandmarkReport report;
  report.sensor = sensor_name;
  long long all_true = 0, all_detected = 0, all_false = 0, all_runs = 0;
  double all_error = 0;
  for (const LandmarkSituation& s : situations) {
    SituationResult res;
    res.name = s.name;
    res.kind = s.kind;
    res.lateral_mm = s.lateral_mm;
    res.runs = o.runs;
    res.true_events = s.kind == "end" ? 1 : static_cast<int>(s.events.size());
    double error_sum = 0;
    for (int run = 0; run < o.runs; ++run) {
      FloorRobotOptions ro;
      ro.body_diameter_mm = o.body_diameter_mm;
      ro.seed = static_cast<std::uint64_t>(run) + 1;
      FloorRobot robot(s.world, {0, 0, 0}, make_sensor(), ro);
      const std::vector<RangeSensorSpec>& specs = robot.Description().sensors;
      LaneOccupancy lane(o, s.length_mm);
      std::vector<RangeReading> readings;
      std::optional<double> end_estimate;
      for (double u = 0;; u = std::min(s.length_mm, u + o.station_mm)) {
        robot.Sense(&readings);
        const Pose2d p = robot.pose();
        std::optional<double> ahead;
        for (std::size_t q = 0; q < specs.size() && q < readings.size(); ++q) {
          // Each reading placed on its field's centre line.
          lane.AddRay(p.x, p.theta + specs[q].bearing_rad, readings[q].distance,
                      specs[q].max_range);
          // A field holding the heading: what it reads may lie straight ahead.
          if (readings[q].distance &&
              std::abs(specs[q].bearing_rad) <= specs[q].half_width_rad)
            ahead =
                std::min(ahead.value_or(*readings[q].distance), *readings[q].distance);
        }
        if (u >= s.length_mm) {
          // The last station: where the wall ahead is, as the forward fields see it.
          if (ahead) end_estimate = p.x + *ahead;
          break;
        }
        robot.Forward(std::min(o.station_mm, s.length_mm - u));
      }
      if (s.kind == "end") {
        if (end_estimate &&
            std::abs(*end_estimate - s.end_wall_mm) <= o.match_tolerance_mm) {
          ++res.detected;
          error_sum += std::abs(*end_estimate - s.end_wall_mm);
        } else if (end_estimate) {
          ++res.false_detections;
        }
        continue;
      }
      const std::vector<LaneEvent> seen = lane.Events();
      std::vector<char> used(s.events.size(), 0);
      for (const LaneEvent& e : seen) {
        std::optional<std::size_t> best;
        for (std::size_t t = 0; t < s.events.size(); ++t) {
          if (used[t] || s.events[t].blocked != e.blocked) continue;
          const double err = std::abs(s.events[t].at_mm - e.at_mm);
          if (err <= o.match_tolerance_mm &&
              (!best || err < std::abs(s.events[*best].at_mm - e.at_mm)))
            best = t;
        }
        if (best) {
          used[*best] = 1;
          ++res.detected;
          error_sum += std::abs(s.events[*best].at_mm - e.at_mm);
        } else {
          ++res.false_detections;
        }
      }
    }
    res.position_error_mm = res.detected > 0 ? error_sum / res.detected : 0;
    all_true += static_cast<long long>(res.true_events) * res.runs;
    all_detected += res.detected;
    all_false += res.false_detections;
    all_runs += res.runs;
    all_error += error_sum;
    report.situations.push_back(res);
  }
  report.detection_rate = all_true > 0 ? static_cast<double>(all_detected) / all_true : 1;
  report.false_per_run = all_runs > 0 ? static_cast<double>(all_false) / all_runs : 0;
  report.position_error_mm = all_detected > 0 ? all_error / all_detected : 0;
  return report;
}

namespace {

struct KindTotals {
  std::string kind;
  long long events = 0, detected = 0, false_detections = 0, runs = 0;
  double error_sum = 0;
};

// The situations' results summed by kind, in the order the kinds first appear.
std::vector<KindTotals> ByKind(const std::vector<SituationResult>& situations) {
  std::vector<KindTotals> kinds;
  for (const SituationResult& s : situations) {
    auto it = std::find_if(kinds.begin(), kinds.end(),
                           [&](const KindTotals& k) { return k.kind == s.kind; });
    if (it == kinds.end()) it = kinds.insert(kinds.end(), KindTotals{s.kind});
    it->events += static_cast<long long>(s.true_events) * s.runs;
    it->detected += s.detected;
    it->false_detections += s.false_detections;
    it->runs += s.runs;
    it->error_sum += s.position_error_mm * s.detected;
  }
  return kinds;
}

}  // namespace

nlohmann::json LandmarkReport::ToJson() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const SituationResult& s : situations) {
    rows.push_back({{"name", s.name},
                    {"kind", s.kind},
                    {"lateral_mm", s.lateral_mm},
                    {"true_events", s.true_events},
                    {"runs", s.runs},
                    {"detected", s.detected},
                    {"detection_rate", s.detection_rate()},
                    {"false_detections", s.false_detections},
                    {"position_error_mm", s.position_error_mm}});
  }
  nlohmann::json kinds = nlohmann::json::array();
  for (const KindTotals& k : ByKind(situations)) {
    kinds.push_back(
        {{"kind", k.kind},
         {"true_events", k.events},
         {"detected", k.detected},
         {"detection_rate",
          k.events > 0 ? nlohmann::json(static_cast<double>(k.detected) / k.events)
                       : nullptr},
         {"false_detections_per_run", static_cast<double>(k.false_detections) /
                                          static_cast<double>(std::max(1LL, k.runs))},
         {"position_error_mm",
          k.detected > 0 ? nlohmann::json(k.error_sum / k.detected) : nullptr}});
  }
  return {{"sensor", sensor},
          {"situations", rows},
          {"kinds", kinds},
          {"detection_rate", detection_rate},
          {"false_detections", false_per_run},
          {"position_error_mm", position_error_mm}};
}

std::string LandmarkReport::Table() const {
  std::string out = fmt::format("landmark detection, {} sensor\n", sensor);
  out += fmt::format("  {:<44} {:>9} {:>7} {:>9}\n", "situation", "detected", "false",
                     "error mm");
  for (const SituationResult& s : situations) {
    // Situations with nothing to detect count false detections only.
    const std::string rate =
        s.true_events > 0 ? fmt::format("{:.0f}%", 100 * s.detection_rate()) : "-";
    const std::string error =
        s.detected > 0 ? fmt::format("{:.1f}", s.position_error_mm) : "-";
    out += fmt::format("  {:<44} {:>9} {:>7} {:>9}\n", s.name, rate, s.false_detections,
                       error);
  }
  out += fmt::format("  {:<44} {:>8.1f}% {:>7.2f} {:>9.1f}\n", "all (false: per run)",
                     100 * detection_rate, false_per_run, position_error_mm);
  out += fmt::format("  by kind (false: per run)\n");
  for (const KindTotals& k : ByKind(situations)) {
    const std::string rate =
        k.events > 0 ? fmt::format("{:.1f}%", 100.0 * k.detected / k.events) : "-";
    const std::string error =
        k.detected > 0 ? fmt::format("{:.1f}", k.error_sum / k.detected) : "-";
    out += fmt::format("  {:<44} {:>9} {:>7.2f} {:>9}\n", k.kind, rate,
                       static_cast<double>(k.false_detections) / std::max(1LL, k.runs),
                       error);
  }
  return out;
}

}  // namespace topocover::floorsim
