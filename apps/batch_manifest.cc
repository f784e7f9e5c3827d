// Reading a batch manifest: its runs' kinds and options, matrices crossed, ids.
#include "topocover/core/json_text.h"
#include "topocover/core/text_file.h"

#include "batch.h"
#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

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
  static const std::vector<Key> kFloor = {
      {"arena", Type::kPath, true},          {"sensor", Type::kString, false},
      {"cell_mm", Type::kNumber, false},     {"body_mm", Type::kNumber, false},
      {"noise_seed", Type::kInteger, false}, {"max_steps", Type::kInteger, false},
      {"resolution", Type::kNumber, false},  {"cell_size", Type::kNumber, false}};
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
         : kind == "floor"     ? kFloor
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
    return Error{where + ": no 'kind' (sim, floor, trial, calibrate or evaluate)", ""};
  BatchRun run;
  run.kind = kind_it->second.Scalar();
  if (std::find(std::begin(kBatchKinds), std::end(kBatchKinds), run.kind) ==
      std::end(kBatchKinds)) {
    return Error{
        fmt::format("{}: kind '{}' is not a kind of run (sim, floor, trial, calibrate or "
                    "evaluate)",
                    where, run.kind),
        ""};
  }
  const std::vector<Key>& keys = KeysOf(run.kind);
  run.options = nlohmann::json::object();
  for (const auto& [name, node] : fields) {
    if (name == "kind") continue;
    const auto key = std::find_if(keys.begin(), keys.end(), [&name = name](const Key& k) {
      return name == k.name;
    });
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
  run.id = run.kind + "-" + Hash(JsonText(run.options));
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
    r.id = r.kind + "-" + Hash(JsonText(r.options));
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

}  // namespace topocover::cli
