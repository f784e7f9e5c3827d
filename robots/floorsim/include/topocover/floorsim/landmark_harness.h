// Landmark detection by sensor type (the source thesis's section 7.1): the landmarks
// of the topological coverage algorithm are changes in the free floor beside a
// strip (an obstacle beginning or ending in the lane of the next strip: an edge, a
// doorway's sides, a corner, a post, an oblique wall coming within reach) and the
// strip's end against a wall ahead. Each canonical situation is a scene the robot
// drives past along a straight strip, with the truth computed from the scene's
// geometry; the robot senses every `station_mm` through the robot interface, places
// each reading at its field's centre bearing, and the lane beside the strip is
// blocked wherever a reading falls in it. Its changes along the strip are the
// detected events, matched to the true ones.
#pragma once

#include "topocover/floorsim/floor_world.h"
#include "topocover/floorsim/range_sensor_model.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace topocover::floorsim {

// One change along the strip: at `at_mm` from the strip's start, the lane becomes
// blocked (`blocked` true) or free.
struct LaneEvent {
  double at_mm = 0;
  bool blocked = false;
};

// The strip runs from (0, 0) along +x for `length_mm`; the floor beside it lies on
// the left (+y). For kind "end", `end_wall_mm` is where the wall across the strip
// stands, and the truth is that position.
struct LandmarkSituation {
  std::string name;  // "doorway 120 mm, 60 mm beside"
  std::string
      kind;  // edge, doorway, convex-corner, concave-corner, post, oblique, clear, end
  double lateral_mm = 0;  // the obstacle's nearest face, from the strip's line
  FloorWorld world;
  double length_mm = 1000;
  std::vector<LaneEvent> events;  // the truth, in order
  double end_wall_mm = 0;         // kind "end"
};

struct LandmarkHarnessOptions {
  double body_diameter_mm = 55.0;
  // The lane: the next strip's, from the body's side to one strip step beyond.
  double strip_step_mm = 55.0;
  double station_mm = 5.0;  // senses every this far along
  double cell_mm = 2.5;     // the lane's occupancy cells
  // A reading says free only the floor short of what it saw by this much (its
  // noise; the controller's range_tolerance plays the same part).
  double free_margin_mm = 15.0;
  // A reading that saw nothing says its whole field's line is free (a laser's, an
  // infra-red sensor's); false: it says nothing (a sonar's silence may be a specular
  // miss, the usual practice for sonar grids).
  bool no_return_is_free = true;
  double match_tolerance_mm = 50;  // a detected event this near a true one of its sense
  // Blocked stretches and free ones shorter than this are merged into their
  // neighbours (a reading's gap between two stations is not a doorway).
  double merge_mm = 15.0;
  int runs = 10;  // seeds of the sensor noise per situation
  bool IsValid(std::string* error) const;
};

// The canonical situations at the lateral distances and angles of the table (the
// lane reaches strip_step + body radius from the strip's line), drawn for a 55 mm
// body and scaled with body_diameter_mm.
std::vector<LandmarkSituation> CanonicalSituations(const LandmarkHarnessOptions& options);

struct SituationResult {
  std::string name, kind;
  double lateral_mm = 0;
  int true_events = 0;  // per run
  int runs = 0;
  int detected = 0;              // true events matched, over the runs
  int false_detections = 0;      // detected events matching none, over the runs
  double position_error_mm = 0;  // mean |detected - true| of the matched
  double detection_rate() const {
    return true_events * runs > 0 ? static_cast<double>(detected) / (true_events * runs)
                                  : 1.0;
  }
};

struct LandmarkReport {
  std::string sensor;
  std::vector<SituationResult> situations;
  double detection_rate = 0;     // over every true event of every run
  double false_per_run = 0;      // false detections per situation run
  double position_error_mm = 0;  // mean over every matched event
  nlohmann::json ToJson() const;
  std::string Table() const;
};

// The lane beside one pass as an occupancy grid of `cell_mm` squares (x along the
// strip from 0 to `length_mm`, y from 0 to the lane's width): each reading's ray marks
// the cells it crossed free (short of its end by `free_margin_mm`) and the cell it
// ended in hit. A cell is blocked when its
// hits outnumber its free crossings; a column is blocked when any of its cells
// is; free gaps shorter than `merge_mm` between blocked stretches close; a column no
// reading crossed takes its neighbour's state; no event is taken within a station of
// the strip's ends (seen from one side only). Rays are in
// the strip's frame (origin on the strip's line, angle from +x).
class LaneOccupancy {
 public:
  LaneOccupancy(const LandmarkHarnessOptions& options, double length_mm);
  // A reading from (x, 0) at `angle_rad`: `distance` to what it saw, or nullopt when
  // it saw nothing within `max_range`.
  void AddRay(double x, double angle_rad, std::optional<double> distance,
              double max_range);
  std::vector<LaneEvent> Events() const;

 private:
  std::size_t Cell(int column, int row) const {
    return static_cast<std::size_t>(column) * static_cast<std::size_t>(rows_) +
           static_cast<std::size_t>(row);
  }
  LandmarkHarnessOptions options_;
  double length_, lane_, cell_;
  int columns_, rows_;
  std::vector<int> hits_, free_;
};

// Runs every situation `runs` times with the sensor `make_sensor` makes.
LandmarkReport RunLandmarkHarness(
    const std::vector<LandmarkSituation>& situations,
    const std::function<std::unique_ptr<RangeSensorModel>()>& make_sensor,
    const std::string& sensor_name, const LandmarkHarnessOptions& options);

}  // namespace topocover::floorsim
