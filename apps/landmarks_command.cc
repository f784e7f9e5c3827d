// topocover landmarks: how well a sensor type detects the topological coverage
// algorithm's landmarks (the source thesis's section 7.1), on canonical situations.
#include "topocover/core/json_text.h"
#include "topocover/floorsim/landmark_harness.h"

#include "cli.h"
#include "floor_sim.h"
#include "gnuplot_figure.h"
#include "sensor_flags.h"

#include <iostream>
#include <map>
#include <memory>

namespace topocover::cli {
namespace {

struct LandmarksArgs {
  std::vector<std::string> types = {"ir"};
  FloorSensorOptions sensor;  // the models' options; `type` is each of `types`
  floorsim::LandmarkHarnessOptions harness;
  std::string figure;
  bool json = false;
};

// Two figures over the sensor types: the detection rate against the obstacle's
// distance beside the strip (the lane's situations), and the matched events'
// position errors as box plots.
Status DrawLandmarkFigures(const std::vector<floorsim::LandmarkReport>& reports,
                           const std::string& stem) {
  Figure rate{"landmark detection against distance beside the strip",
              "obstacle's nearest face from the strip's line, mm",
              "detection rate",
              {},
              std::make_pair(-0.05, 1.05),
              true};
  Figure error{"landmark position error by sensor type",
               "",
               "|detected - true|, mm",
               {},
               {},
               false};
  for (std::size_t k = 0; k < reports.size(); ++k) {
    std::map<double, std::pair<int, int>> by_lateral;  // detected, true
    FigureSeries box{reports[k].sensor, FigureSeries::Style::kBox, {}, {}, 0, false};
    for (const floorsim::SituationResult& s : reports[k].situations) {
      if (s.detected > 0) {
        box.x.push_back(static_cast<double>(k + 1));
        box.y.push_back(s.position_error_mm);
      }
      if (s.kind == "end" || s.kind == "clear" || s.kind == "oblique") continue;
      by_lateral[s.lateral_mm].first += s.detected;
      by_lateral[s.lateral_mm].second += s.true_events * s.runs;
    }
    FigureSeries line{
        reports[k].sensor, FigureSeries::Style::kLine, {}, {}, static_cast<int>(k + 1),
        k % 2 == 1};
    for (const auto& [lateral, counts] : by_lateral) {
      line.x.push_back(lateral);
      line.y.push_back(
          counts.second > 0 ? static_cast<double>(counts.first) / counts.second : 0);
    }
    rate.series.push_back(line);
    if (!box.x.empty()) error.series.push_back(box);
  }
  if (Status s = DrawFigure(rate, stem + "-rate"); !s) return s;
  if (error.series.empty()) return OkStatus();
  return DrawFigure(error, stem + "-error");
}

int RunLandmarks(LandmarksArgs a) {
  std::string why;
  if (!a.harness.IsValid(&why)) {
    std::cerr << "topocover landmarks: " << why << "\n";
    return kExitBadInput;
  }
  std::vector<floorsim::LandmarkReport> reports;
  const std::vector<floorsim::LandmarkSituation> situations =
      floorsim::CanonicalSituations(a.harness);
  for (const std::string& type : a.types) {
    a.sensor.type = type;
    if (!a.sensor.IsValid(&why)) {
      std::cerr << "topocover landmarks: " << why << "\n";
      return kExitBadInput;
    }
    reports.push_back(floorsim::RunLandmarkHarness(
        situations, [&] { return MakeSensorModel(a.sensor); }, type, a.harness));
    if (!a.json) std::cout << reports.back().Table() << std::flush;
  }
  if (a.json) {
    nlohmann::json out;
    if (reports.size() == 1) {
      out = reports[0].ToJson();
    } else {
      out = {{"sensors", nlohmann::json::array()}};
      for (const floorsim::LandmarkReport& r : reports)
        out["sensors"].push_back(r.ToJson());
    }
    std::cout << JsonText(out, 2) << "\n";
  }
  if (!a.figure.empty()) {
    if (Status s = DrawLandmarkFigures(reports, a.figure); !s) {
      std::cerr << "topocover landmarks: --figure: " << s.error().ToString() << "\n";
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace

Runner AddLandmarksCommand(CLI::App& app) {
  auto a = std::make_shared<LandmarksArgs>();
  CLI::App* cmd = app.add_subcommand(
      "landmarks",
      "Drive a robot carrying a sensor type past canonical landmark situations (edges, "
      "doorways, corners, posts, oblique walls, strip ends) and print its detection "
      "rate, false detections and position error (docs/sensors.md)");
  cmd->add_option("--sensor", a->types,
                  "Sensor types, each run in turn (laser, sonar, ir, grid)")
      ->capture_default_str()
      ->delimiter(',')
      ->check(CLI::IsMember({"laser", "sonar", "ir", "grid"}));
  AddSensorModelFlags(cmd, &a->sensor, [](CLI::Option*) {});
  floorsim::LandmarkHarnessOptions& h = a->harness;
  cmd->add_option("--runs", h.runs, "Seeds of the sensor noise per situation")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--body-mm", h.body_diameter_mm, "The robot's diameter")
      ->capture_default_str()
      ->check(CLI::Range(10.0, 500.0));
  cmd->add_option("--strip-step-mm", h.strip_step_mm,
                  "The strips' spacing: the lane beside reaches this beyond the body")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--station-mm", h.station_mm, "Senses every this far along the strip")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 50.0));
  cmd->add_option("--match-mm", h.match_tolerance_mm,
                  "A detected event this near a true one of its sense matches it")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 500.0));
  cmd->add_option("--merge-mm", h.merge_mm,
                  "Free gaps shorter than this between blocked stretches close")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 200.0));
  cmd->add_option("--free-margin-mm", h.free_margin_mm,
                  "A reading says free only the floor short of what it saw by this much")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 500.0));
  cmd->add_flag(
      "--no-return-unknown",
      [h = &a->harness](std::int64_t) { h->no_return_is_free = false; },
      "A reading that saw nothing says nothing (a sonar's silence may be a "
      "specular miss) rather than that its line is free");
  cmd->add_flag("--json", a->json,
                "Print one JSON object instead of the table (several sensors: "
                "{\"sensors\": [...]})");
  cmd->add_option("--figure", a->figure,
                  "Draw STEM-rate.png/.pdf (detection against distance) and "
                  "STEM-error.png/.pdf (position errors) with gnuplot");
  return [a]() { return RunLandmarks(*a); };
}

}  // namespace topocover::cli
