#include "run_record.h"

#include "topocover/core/json_text.h"
#include "topocover/core/text_file.h"

#include <cctype>
#include <string_view>

namespace topocover::cli {
namespace {

using VT = nlohmann::json::value_t;

// Reads typed keys of one JSON object; the first missing or mistyped key is the
// error, named with the object's place in the document.
class Fields {
 public:
  Fields(const nlohmann::json& obj, std::string at, const std::string& source,
         std::optional<Error>* error)
      : obj_(obj), at_(std::move(at)), source_(source), error_(error) {
    if (!*error_ && !obj_.is_object()) Fail("", "an object");
  }

  template <class T>
  T Get(const char* key, VT type, const char* what) {
    const nlohmann::json* v = Find(key, type, what, /*required=*/true);
    return v ? v->get<T>() : T{};
  }
  template <class T>
  std::optional<T> Optional(const char* key, VT type, const char* what) {
    const nlohmann::json* v = Find(key, type, what, /*required=*/false);
    if (!v || v->is_null()) return std::nullopt;
    return v->get<T>();
  }
  const nlohmann::json* Array(const char* key, bool required) {
    return Find(key, VT::array, "an array", required);
  }

 private:
  const nlohmann::json* Find(const char* key, VT type, const char* what, bool required) {
    if (*error_ || !obj_.is_object()) return nullptr;
    const auto it = obj_.find(key);
    if (it == obj_.end() || (!required && it->is_null())) {
      if (required) Fail(key, what);
      return nullptr;
    }
    const bool ok = it->type() == type || (type == VT::number_float && it->is_number()) ||
                    (type == VT::number_integer && it->is_number_integer());
    if (!ok) {
      Fail(key, what);
      return nullptr;
    }
    return &*it;
  }
  void Fail(const std::string& key, const char* what) {
    const std::string place = key.empty() ? at_ : (at_.empty() ? key : at_ + "." + key);
    *error_ = Error{"run.json: '" + place + "' is missing or not " + what +
                        " (files from `topocover sim --out` have it; re-run the "
                        "simulation if this one is older)",
                    source_};
  }

  const nlohmann::json& obj_;
  std::string at_;
  const std::string& source_;
  std::optional<Error>* error_;
};

constexpr const char* kOwnKeys[] = {"env",  "planner", "sensor_range", "world", "trace",
                                    "path", "map",     "map_events",   "log"};

}  // namespace

nlohmann::json ToJson(const RunRecord& run) {
  nlohmann::json j = run.summary.is_object() ? run.summary : nlohmann::json::object();
  j["env"] = run.env;
  j["planner"] = run.planner;
  j["sensor_range"] = run.sensor_range;
  j["world"] = {{"width", run.world.width},
                {"height", run.world.height},
                {"cells", run.world.cells}};
  nlohmann::json trace = nlohmann::json::array();
  for (const RunTraceStep& t : run.trace) {
    trace.push_back({{"step", t.step},
                     {"x", t.x},
                     {"y", t.y},
                     {"heading", t.heading},
                     {"state", t.state},
                     {"behaviour", t.behaviour}});
  }
  j["trace"] = std::move(trace);
  if (!run.path.empty()) {
    nlohmann::json path = nlohmann::json::array();
    for (const CellIndex& c : run.path) path.push_back({c.i, c.j});
    j["path"] = std::move(path);
  }
  if (run.map) {
    nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
    for (const RunMapNode& n : run.map->nodes) {
      nlohmann::json jn = {
          {"id", n.id}, {"tag", n.tag}, {"kind", n.kind}, {"x", n.x}, {"y", n.y}};
      if (n.u) jn["u"] = *n.u;
      if (n.v) jn["v"] = *n.v;
      nodes.push_back(std::move(jn));
    }
    for (const RunMapEdge& e : run.map->edges) {
      nlohmann::json je = {{"source", e.source}, {"target", e.target}, {"kind", e.kind}};
      if (e.length) je["length"] = *e.length;
      if (e.behaviour) je["behaviour"] = *e.behaviour;
      edges.push_back(std::move(je));
    }
    j["map"] = {{"nodes", std::move(nodes)}, {"edges", std::move(edges)}};
    nlohmann::json events = nlohmann::json::array();
    for (const RunMapEvent& e : run.map_events) {
      nlohmann::json ev = {
          {"step", e.step}, {"op", e.op}, {"tag", e.tag}, {"kind", e.kind}};
      if (e.other) ev["other"] = *e.other;
      events.push_back(std::move(ev));
    }
    j["map_events"] = std::move(events);
  }
  if (run.log) {
    nlohmann::json log = nlohmann::json::array();
    for (const RunLogEntry& e : *run.log) {
      log.push_back({{"step", e.step},
                     {"state", e.state},
                     {"behaviour", e.behaviour},
                     {"note", e.note}});
    }
    j["log"] = std::move(log);
  }
  return j;
}

Result<RunRecord> RunRecordFromJson(const nlohmann::json& doc,
                                    const std::string& source) {
  if (!doc.is_object()) return Error{"run.json: not a JSON object", source};
  std::optional<Error> error;
  RunRecord run;
  Fields top(doc, "", source, &error);
  run.env = top.Optional<std::string>("env", VT::string, "a string").value_or("");
  run.planner = top.Optional<std::string>("planner", VT::string, "a string").value_or("");
  run.sensor_range =
      top.Optional<double>("sensor_range", VT::number_float, "a number").value_or(0.0);
  static const nlohmann::json kAbsent;
  const auto world_it = doc.find("world");
  Fields world(world_it != doc.end() ? *world_it : kAbsent, "world", source, &error);
  // Read wide and checked here: a size or a cell past int would wrap.
  const long long w = world.Get<long long>("width", VT::number_integer, "an integer");
  const long long h = world.Get<long long>("height", VT::number_integer, "an integer");
  run.world.cells = world.Get<std::string>("cells", VT::string, "a string");
  const nlohmann::json* trace = top.Array("trace", /*required=*/true);
  if (error) return *error;
  if (w < 1 || h < 1 || w > 65535 || h > 65535) {
    return Error{"run.json: world size " + std::to_string(w) + " x " + std::to_string(h) +
                     " is out of range",
                 source};
  }
  // The cells run-length coded: a class letter and its count, in turn, w x h in all.
  long long coded = 0;
  for (std::size_t k = 0; k < run.world.cells.size();) {
    const char c = run.world.cells[k];
    std::size_t e = k + 1;
    while (e < run.world.cells.size() && e - k <= 12 &&
           std::isdigit(static_cast<unsigned char>(run.world.cells[e])))
      ++e;
    if (std::string_view("ofsru").find(c) == std::string_view::npos || e == k + 1 ||
        (e < run.world.cells.size() &&
         std::isdigit(static_cast<unsigned char>(run.world.cells[e])))) {
      return Error{
          "run.json: 'world.cells' is not run-length coded classes (o, f, s, "
          "r, u each with its count) at character " +
              std::to_string(k + 1),
          source};
    }
    coded += std::stoll(run.world.cells.substr(k + 1, e - k - 1));
    if (coded > w * h) break;
    k = e;
  }
  if (coded != w * h) {
    return Error{"run.json: 'world.cells' codes " + std::to_string(coded) +
                     " cells, not width x height = " + std::to_string(w * h),
                 source};
  }
  run.world.width = static_cast<int>(w);
  run.world.height = static_cast<int>(h);
  if (trace->empty()) return Error{"run.json: 'trace' is empty", source};
  for (std::size_t k = 0; k < trace->size() && !error; ++k) {
    const std::string at = "trace[" + std::to_string(k) + "]";
    Fields f((*trace)[k], at, source, &error);
    RunTraceStep t;
    t.step = f.Get<long long>("step", VT::number_integer, "an integer");
    const long long x = f.Get<long long>("x", VT::number_integer, "an integer");
    const long long y = f.Get<long long>("y", VT::number_integer, "an integer");
    t.heading = f.Optional<std::string>("heading", VT::string, "a string").value_or("N");
    t.state = f.Optional<std::string>("state", VT::string, "a string").value_or("");
    t.behaviour =
        f.Optional<std::string>("behaviour", VT::string, "a string").value_or("");
    if (!error && (x < 0 || y < 0 || x >= w || y >= h))
      return Error{"run.json: " + at + " is outside the world", source};
    t.x = static_cast<int>(x);
    t.y = static_cast<int>(y);
    run.trace.push_back(std::move(t));
  }
  if (const nlohmann::json* path = top.Array("path", /*required=*/false)) {
    for (std::size_t k = 0; k < path->size(); ++k) {
      const nlohmann::json& p = (*path)[k];
      if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() ||
          !p[1].is_number_integer())
        return Error{"run.json: path[" + std::to_string(k) + "] is not [i, j]", source};
      run.path.push_back({p[0].get<int>(), p[1].get<int>()});
    }
  }
  if (doc.contains("map") && !doc["map"].is_null()) {
    Fields m(doc["map"], "map", source, &error);
    const nlohmann::json* nodes = m.Array("nodes", /*required=*/true);
    const nlohmann::json* edges = m.Array("edges", /*required=*/true);
    RunMap map;
    for (std::size_t k = 0; nodes && k < nodes->size(); ++k) {
      Fields f((*nodes)[k], "map.nodes[" + std::to_string(k) + "]", source, &error);
      RunMapNode n;
      n.id = f.Get<long long>("id", VT::number_integer, "an integer");
      n.tag = f.Get<int>("tag", VT::number_integer, "an integer");
      n.kind = f.Get<std::string>("kind", VT::string, "a string");
      n.x = f.Get<double>("x", VT::number_float, "a number");
      n.y = f.Get<double>("y", VT::number_float, "a number");
      n.u = f.Optional<double>("u", VT::number_float, "a number");
      n.v = f.Optional<double>("v", VT::number_float, "a number");
      map.nodes.push_back(std::move(n));
    }
    for (std::size_t k = 0; edges && k < edges->size(); ++k) {
      Fields f((*edges)[k], "map.edges[" + std::to_string(k) + "]", source, &error);
      RunMapEdge e;
      e.source = f.Get<long long>("source", VT::number_integer, "an integer");
      e.target = f.Get<long long>("target", VT::number_integer, "an integer");
      e.kind = f.Get<std::string>("kind", VT::string, "a string");
      e.length = f.Optional<double>("length", VT::number_float, "a number");
      e.behaviour = f.Optional<std::string>("behaviour", VT::string, "a string");
      map.edges.push_back(std::move(e));
    }
    run.map = std::move(map);
  }
  if (const nlohmann::json* events = top.Array("map_events", /*required=*/false)) {
    for (std::size_t k = 0; k < events->size() && !error; ++k) {
      Fields f((*events)[k], "map_events[" + std::to_string(k) + "]", source, &error);
      RunMapEvent e;
      e.step = f.Get<long long>("step", VT::number_integer, "an integer");
      e.op = f.Get<std::string>("op", VT::string, "a string");
      e.tag = f.Get<int>("tag", VT::number_integer, "an integer");
      e.other = f.Optional<int>("other", VT::number_integer, "an integer");
      e.kind = f.Optional<std::string>("kind", VT::string, "a string").value_or("");
      run.map_events.push_back(std::move(e));
    }
  }
  if (const nlohmann::json* log = top.Array("log", /*required=*/false)) {
    run.log.emplace();
    for (std::size_t k = 0; k < log->size() && !error; ++k) {
      Fields f((*log)[k], "log[" + std::to_string(k) + "]", source, &error);
      RunLogEntry e;
      e.step = f.Get<long long>("step", VT::number_integer, "an integer");
      e.state = f.Get<std::string>("state", VT::string, "a string");
      e.behaviour = f.Get<std::string>("behaviour", VT::string, "a string");
      e.note = f.Optional<std::string>("note", VT::string, "a string").value_or("");
      run.log->push_back(std::move(e));
    }
  }
  if (error) return *error;
  run.summary = doc;
  for (const char* key : kOwnKeys) run.summary.erase(key);
  return run;
}

Result<RunRecord> ReadRunRecord(const std::string& path) {
  Result<std::string> text = ReadTextFile(path, "the run file");
  if (!text) return text.error();
  const nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
  if (doc.is_discarded()) return Error{"not valid JSON", path};
  return RunRecordFromJson(doc, path);
}

Status WriteRunRecord(const RunRecord& run, const std::string& path) {
  return WriteTextFile(path, JsonText(ToJson(run)) + "\n");
}

}  // namespace topocover::cli
