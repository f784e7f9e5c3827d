#include "batch_kinds.h"

#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/floor.h"
#include "topocover/core/text_file.h"
#include "topocover/evaluation/evaluate_path.h"
#include "topocover/evaluation/evaluate_trial.h"

#include "arena_flags.h"
#include "floor_sim.h"
#include "sim_job.h"
#include <fcntl.h>
#include <fmt/core.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

Result<nlohmann::json> RunSim(const BatchRun& run, const fs::path& dir) {
  const nlohmann::json& o = run.options;
  SimJobOptions so;
  so.world.env_file = o.value("env", "");
  so.world.map_file = o.value("map", "");
  if (o.contains("cell_size")) so.world.cell_size_m = o["cell_size"].get<double>();
  if (o.contains("resolution")) so.world.resolution_m = o["resolution"].get<double>();
  so.planner = o.value("planner", so.planner);
  if (o.contains("seed")) {
    if (o["seed"].get<long long>() < 0) return Error{"'seed' must not be negative", ""};
    so.seed = o["seed"].get<std::uint64_t>();
  }
  if (o.contains("sensor_range"))
    so.robot.sensor_range_cells = o["sensor_range"].get<double>();
  if (o.contains("max_steps")) so.simulation.max_steps = o["max_steps"].get<long long>();
  if (std::string why; !so.IsValid(&why)) return Error{why, ""};
  Result<SimJob> job = RunSimJob(so);
  if (!job) return job.error();
  RunRecord record;
  if (Status s = WriteSimFolder(dir.string(), *job, &record); !s) return s.error();
  // The run's summary: run.json without its path, trace, world and map.
  nlohmann::json doc = ToJson(record);
  for (const char* bulky :
       {"path", "trace", "world", "map", "log", "map_events", "coverage_curve"}) {
    doc.erase(bulky);
  }
  return doc;
}

// A coverage run on the continuous floor, as `topocover sim --arena --out` makes one.
Result<nlohmann::json> RunFloor(const BatchRun& run, const fs::path& dir) {
  const nlohmann::json& o = run.options;
  FloorSimOptions fo;
  fo.arena_file = o["arena"].get<std::string>();
  fo.sensor.type = o.value("sensor", fo.sensor.type);
  if (o.contains("cell_mm")) fo.cell_mm = o["cell_mm"].get<double>();
  if (o.contains("resolution")) fo.map_resolution_m = o["resolution"].get<double>();
  if (o.contains("cell_size")) fo.map_cell_m = o["cell_size"].get<double>();
  if (o.contains("body_mm")) fo.robot.body_diameter_mm = o["body_mm"].get<double>();
  if (o.contains("noise_seed")) {
    if (o["noise_seed"].get<long long>() < 0)
      return Error{"'noise_seed' must not be negative", ""};
    fo.robot.seed = o["noise_seed"].get<std::uint64_t>();
  }
  if (o.contains("max_steps")) fo.max_steps = o["max_steps"].get<long long>();
  if (std::string why; !fo.IsValid(&why)) return Error{why, ""};
  Result<FloorSimResult> r = RunFloorSim(fo);
  if (!r) return r.error();
  if (Status s = WriteFloorSimFolder(dir.string(), *r); !s) return s.error();
  return r->json;
}

// A floor calibration from its points, as `topocover calibrate floor` makes one:
// DIR/floor.yml.
Result<nlohmann::json> RunCalibrate(const BatchRun& run, const fs::path& dir) {
  const nlohmann::json& o = run.options;
  Result<std::vector<FloorCorrespondence>> points =
      LoadFloorPoints(o["points"].get<std::string>());
  if (!points) return points.error();
  std::optional<CameraIntrinsics> camera;
  if (o.contains("camera")) {
    Result<CameraIntrinsics> c = ReadCameraYaml(o["camera"].get<std::string>());
    if (!c) return c.error();
    camera = *c;
  }
  FloorOptions fo;
  fo.model = camera ? FloorModel::kPose : FloorModel::kPlanar;
  fo.radial_terms = o.value("radial_terms", fo.radial_terms);
  fo.image_width = o.value("width", 640);
  fo.image_height = o.value("height", 480);
  Result<FloorSummary> s = CalibrateFloor(*points, fo, camera ? &*camera : nullptr);
  if (!s) return s.error();
  if (Status w = WriteFloorYaml((dir / "floor.yml").string(), *s); !w) return w.error();
  return s->ToJson();
}

Result<nlohmann::json> RunEvaluate(const BatchRun& run, const fs::path& dir,
                                   const fs::path& out_dir) {
  const nlohmann::json& o = run.options;
  TrialEvaluationOptions eo;
  eo.background = o.value("background", "");
  eo.robot_diameter_mm = o.value("robot_diameter_mm", eo.robot_diameter_mm);
  eo.robot_height_mm = o.value("robot_height_mm", eo.robot_height_mm);
  eo.dx_mm = o.value("dx_mm", eo.dx_mm);
  eo.mm_per_px = o.value("mm_per_px", eo.mm_per_px);
  eo.max_gap_s = o.value("max_gap_s", eo.max_gap_s);
  eo.intervals.resamples = o.value("resamples", eo.intervals.resamples);
  eo.visible_only = o.value("visible_only", false);
  eo.intervals.arc_tolerance_mm = 0.01;
  TrialInputs in;
  in.video = o["video"].get<std::string>();
  in.floor_file = o["floor"].get<std::string>();
  // A floor the manifest's calibrate run makes.
  if (!run.needs.empty())
    in.floor_file = (out_dir / run.needs.front() / "floor.yml").string();
  in.camera_file = o.value("camera", "");
  Result<FloorCalibration> floor = ReadFloorWithCamera(in.floor_file, in.camera_file);
  if (!floor) return floor.error();
  in.floor = *floor;
  ArenaFlags arena_flags;
  arena_flags.file = o["arena"].get<std::string>();
  in.arena_file = arena_flags.file;
  Result<ArenaFloor> arena = ArenaFloorFrom(arena_flags, eo.robot_diameter_mm);
  if (!arena) return arena.error();
  in.arena = std::move(*arena);
  in.footprint.diameter_mm = eo.robot_diameter_mm;
  Result<TrialEvaluation> e = EvaluateTrial(std::move(in), eo, dir.string());
  if (!e) return e.error();
  return e->ToJson();
}

// A child process of this binary (/proc/self/exe) with `args`, its stdout to `out`
// (empty: discarded); its pid or an error.
Result<pid_t> SpawnSelf(const std::vector<std::string>& args, const fs::path& out) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.empty() ? "/dev/null" : out.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> all = {"topocover"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc =
      posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    return Error{std::string("cannot start: ") + std::strerror(rc), args.front()};
  return pid;
}

int WaitFor(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// An emulated Khepera trial in virtual time, as scripts/demo.sh runs one: `topocover
// emulate --lockstep` behind a pty, `topocover khepera --arena` driving it; the
// summary is the trial's (with its run metrics from the odometry) and the truth's
// C, L, L0 and path as truth_C, ....
Result<nlohmann::json> RunTrial(const BatchRun& run, const fs::path& dir) {
  const nlohmann::json& o = run.options;
  const std::string arena = o["arena"].get<std::string>();
  const std::string baud = std::to_string(o.value("baud", 115200));
  const fs::path link = dir / "kh";
  std::vector<std::string> emulate = {
      "emulate",          "--arena",     arena,     "--lockstep",
      "--baud",           baud,          "--seed",  std::to_string(o.value("seed", 1)),
      "--link",           link.string(), "--truth", (dir / "truth.csv").string(),
      "--client-timeout", "0.05"};
  if (o.contains("faults")) {
    emulate.push_back("--faults");
    emulate.push_back(o["faults"].get<std::string>());
  }
  Result<pid_t> emulator = SpawnSelf(emulate, {});
  if (!emulator) return emulator.error();
  for (int k = 0; k < 400 && !fs::exists(link); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (!fs::exists(link)) {
    kill(*emulator, SIGKILL);
    WaitFor(*emulator);
    return Error{"the emulator made no serial link", arena};
  }
  std::vector<std::string> khepera = {"khepera",
                                      "--port",
                                      link.string(),
                                      "--baud",
                                      baud,
                                      "--timeout",
                                      o.contains("faults") ? "0.05" : "2",
                                      "--retries",
                                      "10",
                                      "--log",
                                      (dir / "trial.jsonl").string(),
                                      "--arena",
                                      arena,
                                      "--out",
                                      dir.string(),
                                      "--json"};
  if (o.contains("max_steps")) {
    khepera.push_back("--max-steps");
    khepera.push_back(std::to_string(o["max_steps"].get<long long>()));
  }
  Result<pid_t> client = SpawnSelf(khepera, dir / "trial.json");
  const int code = client ? WaitFor(*client) : -1;
  kill(*emulator, SIGINT);
  WaitFor(*emulator);  // its truth written whole
  if (!client) return client.error();
  Result<std::string> text =
      ReadTextFile((dir / "trial.json").string(), "the trial's summary");
  if (!text) return text.error();
  nlohmann::json summary = nlohmann::json::parse(*text, nullptr, false);
  if (!summary.is_object())
    return Error{fmt::format("the trial ended with exit {} and no summary", code), arena};
  if (code != 0) {
    return Error{fmt::format("the trial ended with exit {}: {}", code,
                             summary.value("reason", std::string("?"))),
                 arena};
  }
  // The truth's numbers beside the odometry's.
  Result<PathRunInputs> in = TruthRunInputs((dir / "truth.csv").string());
  if (!in) return in.error();
  ArenaFlags flags;
  flags.file = arena;
  Result<ArenaFloor> floor = ArenaFloorFrom(flags, 55.0);
  if (!floor) return floor.error();
  Result<PathRunEvaluation> e = EvaluatePathRun(*floor, arena, *in, PathRunOptions{});
  if (!e) return e.error();
  const nlohmann::json t = e->ToJson();
  for (const char* key : {"C", "L", "L0", "path_length_mm", "turns"})
    summary[std::string("truth_") + key] =
        t.contains(key) ? t[key] : nlohmann::json(nullptr);
  summary.erase("coverage_curve");
  return summary;
}

}  // namespace

Result<nlohmann::json> RunOneOfBatch(const BatchRun& run, const fs::path& dir,
                                     const fs::path& out_dir) {
  if (run.kind == "sim") return RunSim(run, dir);
  if (run.kind == "floor") return RunFloor(run, dir);
  if (run.kind == "trial") return RunTrial(run, dir);
  if (run.kind == "calibrate") return RunCalibrate(run, dir);
  return RunEvaluate(run, dir, out_dir);
}

}  // namespace topocover::cli
