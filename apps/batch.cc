#include "batch.h"

#include "topocover/calibration/camera_yaml.h"
#include "topocover/calibration/floor.h"
#include "topocover/core/text_file.h"
#include "topocover/core/version.h"
#include "topocover/evaluation/evaluate_path.h"
#include "topocover/evaluation/evaluate_trial.h"
#include "topocover/vision/renderer.h"

#include "arena_flags.h"
#include "sim_job.h"
#include <fcntl.h>
#include <fmt/core.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

enum class Type { kString, kPath, kNumber, kInteger, kBool };

// A kind's options: name, type, required.
struct Key {
  const char* name;
  Type type;
  bool required;
};
const std::vector<Key>& KeysOf(const std::string& kind) {
  static const std::vector<Key> kSim = {{"env", Type::kPath, false},
                                        {"map", Type::kPath, false},
                                        {"cell_size", Type::kNumber, false},
                                        {"resolution", Type::kNumber, false},
                                        {"planner", Type::kString, false},
                                        {"seed", Type::kInteger, false},
                                        {"sensor_range", Type::kNumber, false},
                                        {"max_steps", Type::kInteger, false}};
  static const std::vector<Key> kEvaluate = {{"video", Type::kPath, true},
                                             {"floor", Type::kPath, true},
                                             {"arena", Type::kPath, true},
                                             {"camera", Type::kPath, false},
                                             {"background", Type::kPath, false},
                                             {"robot_diameter_mm", Type::kNumber, false},
                                             {"robot_height_mm", Type::kNumber, false},
                                             {"dx_mm", Type::kNumber, false},
                                             {"mm_per_px", Type::kNumber, false},
                                             {"max_gap_s", Type::kNumber, false},
                                             {"resamples", Type::kInteger, false},
                                             {"visible_only", Type::kBool, false}};
  static const std::vector<Key> kTrial = {{"arena", Type::kPath, true},
                                          {"seed", Type::kInteger, false},
                                          {"faults", Type::kString, false},
                                          {"baud", Type::kInteger, false},
                                          {"max_steps", Type::kInteger, false}};
  static const std::vector<Key> kCalibrate = {
      {"name", Type::kString, true},     {"points", Type::kPath, true},
      {"camera", Type::kPath, false},    {"width", Type::kInteger, false},
      {"height", Type::kInteger, false}, {"radial_terms", Type::kInteger, false}};
  return kind == "sim"         ? kSim
         : kind == "trial"     ? kTrial
         : kind == "calibrate" ? kCalibrate
                               : kEvaluate;
}

// A YAML scalar as JSON of the key's type, or an error in words.
Result<nlohmann::json> Value(const YAML::Node& node, Type type, const fs::path& base) {
  if (!node.IsScalar()) return Error{"expected a single value", ""};
  const std::string text = node.Scalar();
  try {
    switch (type) {
      case Type::kString:
        return nlohmann::json(text);
      case Type::kPath: {
        const fs::path p(text);
        return nlohmann::json(
            (p.is_absolute() ? p : base / p).lexically_normal().string());
      }
      case Type::kNumber: {
        const double v = node.as<double>();
        if (!std::isfinite(v)) return Error{"expected a finite number, got " + text, ""};
        return nlohmann::json(v);
      }
      case Type::kInteger:
        return nlohmann::json(node.as<long long>());
      case Type::kBool:
        return nlohmann::json(node.as<bool>());
    }
  } catch (const YAML::Exception&) {
  }
  static const char* kWhat[] = {"text", "a path", "a number", "a whole number",
                                "true or false"};
  return Error{fmt::format("expected {}, got '{}'", kWhat[static_cast<int>(type)], text),
               ""};
}

// FNV-1a, 64 bits: a run's id from its options, the same on every machine.
std::string Hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:012x}", h & 0xffffffffffffull);
}

// One run from a map of scalars; `where` names it in errors.
Result<BatchRun> RunFrom(const std::map<std::string, YAML::Node>& fields,
                         const std::string& where, const fs::path& base) {
  const auto kind_it = fields.find("kind");
  if (kind_it == fields.end() || !kind_it->second.IsScalar())
    return Error{where + ": no 'kind' (sim, trial or evaluate)", ""};
  BatchRun run;
  run.kind = kind_it->second.Scalar();
  if (std::find(std::begin(kBatchKinds), std::end(kBatchKinds), run.kind) ==
      std::end(kBatchKinds)) {
    return Error{
        fmt::format("{}: kind '{}' is not a kind of run (sim, trial or evaluate)", where,
                    run.kind),
        ""};
  }
  const std::vector<Key>& keys = KeysOf(run.kind);
  run.options = nlohmann::json::object();
  for (const auto& [name, node] : fields) {
    if (name == "kind") continue;
    const auto key = std::find_if(keys.begin(), keys.end(),
                                  [&](const Key& k) { return name == k.name; });
    if (key == keys.end()) {
      std::string known;
      for (const Key& k : keys) {
        if (!known.empty()) known += ", ";
        known += k.name;
      }
      return Error{fmt::format("{}: '{}' is not an option of a {} run (its options: {})",
                               where, name, run.kind, known),
                   ""};
    }
    // An evaluation's floor made by a calibrate run of the manifest.
    const bool by_run = run.kind == "evaluate" && name == "floor" && node.IsScalar() &&
                        node.Scalar().rfind("calibrate:", 0) == 0;
    Result<nlohmann::json> v = Value(node, by_run ? Type::kString : key->type, base);
    if (!v) return Error{fmt::format("{}: '{}': {}", where, name, v.error().message), ""};
    run.options[name] = *v;
  }
  for (const Key& k : keys) {
    if (k.required && !run.options.contains(k.name))
      return Error{fmt::format("{}: a {} run needs '{}'", where, run.kind, k.name), ""};
  }
  if (run.kind == "sim" && run.options.contains("env") && run.options.contains("map"))
    return Error{where + ": give 'env' or 'map', not both", ""};
  run.id = run.kind + "-" + Hash(run.options.dump());
  return run;
}

std::map<std::string, YAML::Node> Fields(const YAML::Node& node) {
  std::map<std::string, YAML::Node> out;
  for (const auto& kv : node) out[kv.first.as<std::string>()] = kv.second;
  return out;
}

// Every combination of a matrix's list values (scalars stay as they are).
Status ExpandMatrix(const YAML::Node& matrix, const std::string& where,
                    const fs::path& base, std::vector<BatchRun>* runs) {
  if (!matrix.IsMap()) return Error{where + ": expected a map of options to values", ""};
  std::vector<std::pair<std::string, std::vector<YAML::Node>>> axes;
  for (const auto& [name, node] : Fields(matrix)) {
    std::vector<YAML::Node> values;
    if (node.IsSequence()) {
      for (const YAML::Node& v : node) values.push_back(v);
      if (values.empty()) return Error{where + ": '" + name + "' lists no values", ""};
    } else {
      values.push_back(node);
    }
    axes.emplace_back(name, std::move(values));
  }
  std::vector<std::size_t> at(axes.size(), 0);
  for (std::size_t n = 0;; ++n) {
    std::map<std::string, YAML::Node> fields;
    for (std::size_t a = 0; a < axes.size(); ++a)
      fields[axes[a].first] = axes[a].second[at[a]];
    Result<BatchRun> run =
        RunFrom(fields, fmt::format("{}, combination {}", where, n + 1), base);
    if (!run) return run.error();
    runs->push_back(std::move(*run));
    std::size_t a = 0;
    for (; a < axes.size(); ++a) {
      if (++at[a] < axes[a].second.size()) break;
      at[a] = 0;
    }
    if (a == axes.size()) return OkStatus();
  }
}

Status WriteAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  if (Status s = WriteTextFile(tmp.string(), text); !s) return s;
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return Error{"cannot rename into place: " + ec.message(), path.string()};
  return OkStatus();
}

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
  if (Status s = WriteSimFolder(dir.string(), *job); !s) return s.error();
  // The run's summary: run.json without its path, trace, world and map.
  Result<std::string> text =
      ReadTextFile((dir / "run.json").string(), "the run's record");
  if (!text) return text.error();
  nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
  if (!doc.is_object()) return Error{"not a JSON object", (dir / "run.json").string()};
  for (const char* bulky :
       {"path", "trace", "world", "map", "log", "map_events", "coverage_curve"}) {
    doc.erase(bulky);
  }
  return doc;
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
  Result<std::vector<TruthPose>> truth = LoadTruthCsv((dir / "truth.csv").string());
  if (!truth) return truth.error();
  ArenaFlags flags;
  flags.file = arena;
  Result<ArenaFloor> floor = ArenaFloorFrom(flags, 55.0);
  if (!floor) return floor.error();
  PathRunInputs in;
  in.path_source = (dir / "truth.csv").string();
  in.path_kind = "truth";
  for (const TruthPose& p : *truth) {
    in.path_mm.push_back(Point2d{p.x_mm, p.y_mm});
    in.times_s.push_back(p.t_s);
  }
  Result<PathRunEvaluation> e = EvaluatePathRun(*floor, arena, in, PathRunOptions{});
  if (!e) return e.error();
  const nlohmann::json t = e->ToJson();
  for (const char* key : {"C", "L", "L0", "path_length_mm", "turns"})
    summary[std::string("truth_") + key] =
        t.contains(key) ? t[key] : nlohmann::json(nullptr);
  summary.erase("coverage_curve");
  return summary;
}

}  // namespace

Result<BatchManifest> ReadBatchManifest(const std::string& path) {
  Result<std::string> text = ReadTextFile(path, "the batch manifest");
  if (!text) return text.error();
  YAML::Node root;
  try {
    root = YAML::Load(*text);
  } catch (const YAML::Exception& e) {
    return Error{"not YAML: " + e.msg, path, e.mark.line + 1, e.mark.column + 1};
  }
  if (!root.IsMap()) return Error{"expected a map with 'runs:' and/or 'matrix:'", path};
  const fs::path base = fs::absolute(path).parent_path();
  BatchManifest m;
  m.source = path;
  try {
    for (const auto& [name, node] : Fields(root)) {
      if (name != "runs" && name != "matrix")
        return Error{"'" + name + "' is not a manifest's key (runs, matrix)", path};
    }
    if (const YAML::Node runs = root["runs"]) {
      if (!runs.IsSequence()) return Error{"'runs' must be a list", path};
      for (std::size_t k = 0; k < runs.size(); ++k) {
        const std::string where =
            fmt::format("runs[{}] (line {})", k, runs[k].Mark().line + 1);
        if (!runs[k].IsMap()) return Error{where + ": expected a map of options", path};
        Result<BatchRun> run = RunFrom(Fields(runs[k]), where, base);
        if (!run) return Error{run.error().message, path};
        m.runs.push_back(std::move(*run));
      }
    }
    if (const YAML::Node matrix = root["matrix"]) {
      std::vector<YAML::Node> matrices;
      if (matrix.IsSequence()) {
        for (const YAML::Node& one : matrix) matrices.push_back(one);
      } else {
        matrices.push_back(matrix);
      }
      for (std::size_t k = 0; k < matrices.size(); ++k) {
        const std::string where = fmt::format(
            "matrix{} (line {})", matrix.IsSequence() ? fmt::format("[{}]", k) : "",
            matrices[k].Mark().line + 1);
        if (Status s = ExpandMatrix(matrices[k], where, base, &m.runs); !s)
          return Error{s.error().message, path};
      }
    }
  } catch (const YAML::Exception& e) {
    return Error{e.msg, path, e.mark.line + 1, e.mark.column + 1};
  }
  if (m.runs.empty()) return Error{"no runs: give 'runs:' or 'matrix:'", path};
  // Evaluations of a floor a calibrate run makes: the run named, needed, and its id
  // part of theirs (a new calibration is a new evaluation).
  std::map<std::string, const BatchRun*> calibrations;
  for (const BatchRun& r : m.runs) {
    if (r.kind != "calibrate") continue;
    const std::string name = r.options["name"].get<std::string>();
    const auto [it, added] = calibrations.emplace(name, &r);
    if (!added && it->second->id != r.id)
      return Error{"two calibrate runs are named '" + name + "'", path};
  }
  for (BatchRun& r : m.runs) {
    if (r.kind != "evaluate" || !r.options["floor"].is_string()) continue;
    const std::string floor = r.options["floor"].get<std::string>();
    if (floor.rfind("calibrate:", 0) != 0) continue;
    const auto it = calibrations.find(floor.substr(10));
    if (it == calibrations.end())
      return Error{"'floor: " + floor + "': no calibrate run of that name", path};
    r.needs = {it->second->id};
    r.options["floor_run"] = it->second->id;
    r.id = r.kind + "-" + Hash(r.options.dump());
  }
  // The same options twice are one run, done once.
  std::set<std::string> seen;
  std::vector<BatchRun> unique;
  for (BatchRun& r : m.runs)
    if (seen.insert(r.id).second) unique.push_back(std::move(r));
  m.runs = std::move(unique);
  return m;
}

nlohmann::json ListRuns(const BatchManifest& manifest) {
  nlohmann::json out = nlohmann::json::array();
  for (const BatchRun& r : manifest.runs) {
    nlohmann::json inputs = nlohmann::json::array();
    for (const Key& k : KeysOf(r.kind)) {
      // A floor a calibrate run makes is among `needs`, not a file to wait for.
      const bool by_run = !r.needs.empty() && std::string(k.name) == "floor";
      if (k.type == Type::kPath && r.options.contains(k.name) && !by_run)
        inputs.push_back(r.options[k.name]);
    }
    out.push_back({{"id", r.id},
                   {"kind", r.kind},
                   {"inputs", std::move(inputs)},
                   {"needs", r.needs}});
  }
  return out;
}

bool BatchOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (out_dir.empty()) return fail("the output folder must be named");
  if (jobs < 1 || jobs > 256) return fail("jobs must be 1 to 256");
  if (shard_count < 1 || shard_index < 1 || shard_index > shard_count)
    return fail(fmt::format("shard {}/{}: expected i/N with 1 <= i <= N", shard_index,
                            shard_count));
  return true;
}

nlohmann::json BatchSummary::ToJson() const {
  return {{"runs", runs},
          {"skipped", skipped},
          {"done", done},
          {"failed", failed},
          {"seconds", seconds}};
}

std::string BatchSummary::BriefReport() const {
  return fmt::format(
      "topocover batch: {} runs: {} done now, {} found complete, {} failed ({:.1f} s)\n",
      runs, done, skipped, failed, seconds);
}

Result<BatchSummary> RunBatch(const BatchManifest& manifest, const BatchOptions& options,
                              const std::function<void(const std::string&)>& progress) {
  if (std::string why; !options.IsValid(&why)) return Error{why, ""};
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) return Error{"cannot create the folder: " + ec.message(), options.out_dir};
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<const BatchRun*> mine;
  for (std::size_t k = 0; k < manifest.runs.size(); ++k) {
    const bool in_shard =
        static_cast<int>(k % static_cast<std::size_t>(options.shard_count)) ==
        options.shard_index - 1;
    const bool wanted =
        options.only_id.empty() ? in_shard : manifest.runs[k].id == options.only_id;
    if (wanted) mine.push_back(&manifest.runs[k]);
  }
  if (!options.only_id.empty() && mine.empty())
    return Error{"no run of id " + options.only_id + " in the manifest", manifest.source};
  // First the calibrations: this shard's, and those its evaluations need.
  std::set<std::string> needed;
  for (const BatchRun* r : mine) needed.insert(r->needs.begin(), r->needs.end());
  std::vector<const BatchRun*> first, then;
  for (const BatchRun* r : mine) (r->kind == "calibrate" ? first : then).push_back(r);
  for (const BatchRun& r : manifest.runs) {
    if (needed.count(r.id) && std::find(first.begin(), first.end(), &r) == first.end())
      first.push_back(&r);
  }
  // With --run, the calibration an evaluation needs must be complete already (the
  // workflow engine ran it as its own job).
  if (!options.only_id.empty()) {
    for (const std::string& id : needed) {
      if (!fs::exists(fs::path(options.out_dir) / id / "run.done.json"))
        return Error{"its calibration " + id + " is not complete", options.only_id};
    }
    first.erase(
        std::remove_if(first.begin(), first.end(),
                       [&](const BatchRun* r) { return needed.count(r->id) > 0; }),
        first.end());
  }
  BatchSummary summary;
  summary.runs = static_cast<int>(first.size() + then.size());
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  int ended = 0;
  auto note = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex);
    ++ended;
    if (progress) progress(fmt::format("[{}/{}] {}", ended, summary.runs, line));
  };
  const std::vector<const BatchRun*>* queue = &first;
  auto work = [&] {
    for (std::size_t k = next++; k < queue->size(); k = next++) {
      const BatchRun& run = *(*queue)[k];
      const fs::path final_dir = fs::path(options.out_dir) / run.id;
      // A calibration is made in a folder of its own and renamed into place: two
      // shards may make the same one at once.
      const fs::path dir =
          run.kind == "calibrate"
              ? fs::path(options.out_dir) /
                    fmt::format(".{}.{}.{}", run.id, getpid(),
                                std::hash<std::thread::id>{}(std::this_thread::get_id()))
              : final_dir;
      if (fs::exists(final_dir / "run.done.json")) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          ++summary.skipped;
        }
        note(run.id + " found complete");
        continue;
      }
      // A folder cut short (killed) or failed before is made again from nothing.
      std::error_code rm;
      fs::remove_all(dir, rm);
      fs::create_directories(dir, rm);
      const auto start = std::chrono::steady_clock::now();
      Result<nlohmann::json> result =
          rm ? Result<nlohmann::json>(
                   Error{"cannot create the folder: " + rm.message(), dir.string()})
          : run.kind == "sim"       ? RunSim(run, dir)
          : run.kind == "trial"     ? RunTrial(run, dir)
          : run.kind == "calibrate" ? RunCalibrate(run, dir)
                                    : RunEvaluate(run, dir, options.out_dir);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      nlohmann::json record = {{"id", run.id},
                               {"kind", run.kind},
                               {"options", run.options},
                               {"suite_version", std::string(kSuiteVersion)},
                               {"seconds", seconds}};
      if (result) {
        record["status"] = "done";
        record["summary"] = std::move(*result);
        if (Status s = WriteAtomically(dir / "run.done.json", record.dump(2) + "\n");
            !s) {
          result = s.error();
        }
        if (result && dir != final_dir) {
          std::error_code mv;
          fs::remove_all(final_dir, mv);  // a failed or cut-short one before
          fs::rename(dir, final_dir, mv);
          if (mv) fs::remove_all(dir, mv);  // another shard's is in place: it is the same
        }
      }
      if (!result) {
        record["status"] = "failed";
        record["error"] = result.error().ToString();
        if (dir != final_dir) {
          std::error_code mv;
          fs::remove_all(dir, mv);
          fs::create_directories(final_dir, mv);
        }
        (void)WriteAtomically(final_dir / "run.failed.json", record.dump(2) + "\n");
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++(result ? summary.done : summary.failed);
      }
      note(result ? fmt::format("{} done ({:.1f} s)", run.id, seconds)
                  : fmt::format("{} FAILED: {}", run.id, result.error().ToString()));
    }
  };
  for (const auto* phase : {&first, &then}) {
    queue = phase;
    next = 0;
    std::vector<std::thread> pool;
    const int threads = std::min<int>(options.jobs, static_cast<int>(phase->size()));
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
  }
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

std::string BatchTable::Csv() const {
  auto field = [](const nlohmann::json& v) -> std::string {
    if (v.is_null()) return "";
    std::string s = v.is_string() ? v.get<std::string>() : v.dump();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out;
  auto line = [&](const std::vector<nlohmann::json>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c) out += ',';
      out += field(cells[c]);
    }
    out += '\n';
  };
  line(std::vector<nlohmann::json>(columns.begin(), columns.end()));
  for (const auto& row : rows) line(row);
  return out;
}

nlohmann::json BatchTable::ToJson() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : rows) {
    nlohmann::json o = nlohmann::json::object();
    for (std::size_t c = 0; c < columns.size(); ++c) o[columns[c]] = row[c];
    out.push_back(std::move(o));
  }
  return out;
}

Result<BatchTable> MergeBatchFolders(const std::vector<std::string>& dirs) {
  std::map<std::string, nlohmann::json> records;  // by id
  for (const std::string& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) return Error{"not a batch folder", d};
    for (const fs::directory_entry& e : fs::directory_iterator(d, ec)) {
      for (const char* name : {"run.done.json", "run.failed.json"}) {
        const fs::path file = e.path() / name;
        if (!fs::exists(file)) continue;
        Result<std::string> text = ReadTextFile(file.string(), "a batch run's record");
        if (!text) return text.error();
        nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
        if (j.is_discarded() || !j.is_object() || !j.contains("id"))
          return Error{"not a batch run's record", file.string()};
        const std::string id = j["id"].is_string() ? j["id"].get<std::string>() : "";
        if (id.empty())
          return Error{"a batch run's record without its id", file.string()};
        records[id] = std::move(j);
        break;  // done wins over a failure before it
      }
    }
    if (ec) return Error{"cannot list: " + ec.message(), d};
  }
  BatchTable t;
  t.columns = {"id", "kind", "status", "seconds", "error"};
  std::set<std::string> option_keys, summary_keys;
  for (const auto& [id, j] : records) {
    const nlohmann::json options = j.value("options", nlohmann::json::object());
    const nlohmann::json summary = j.value("summary", nlohmann::json::object());
    for (const auto& [k, v] : options.items()) option_keys.insert(k);
    for (const auto& [k, v] : summary.items())
      if (v.is_primitive() && !v.is_null()) summary_keys.insert(k);
  }
  for (const std::string& k : option_keys) t.columns.push_back("option." + k);
  for (const std::string& k : summary_keys) t.columns.push_back(k);
  for (const auto& [id, j] : records) {
    std::vector<nlohmann::json> row;
    row.push_back(id);
    row.push_back(j.value("kind", ""));
    row.push_back(j.value("status", ""));
    row.push_back(j.value("seconds", nlohmann::json(nullptr)));
    row.push_back(j.value("error", nlohmann::json(nullptr)));
    const nlohmann::json options = j.value("options", nlohmann::json::object());
    const nlohmann::json summary = j.value("summary", nlohmann::json::object());
    for (const std::string& k : option_keys)
      row.push_back(options.contains(k) ? options[k] : nlohmann::json(nullptr));
    for (const std::string& k : summary_keys) {
      const bool has = summary.contains(k) && summary[k].is_primitive();
      row.push_back(has ? summary[k] : nlohmann::json(nullptr));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace topocover::cli
