#include "report_html.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include <cstdint>
#include <map>
#include <vector>

namespace topocover::cli {
namespace {

std::string Base64(const std::vector<std::uint8_t>& bytes) {
  using namespace boost::archive::iterators;
  using It = base64_from_binary<transform_width<const std::uint8_t*, 6, 8>>;
  std::string out(It(bytes.data()), It(bytes.data() + bytes.size()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

template <class T>
void AppendLittleEndian(std::vector<std::uint8_t>* out, T v) {
  for (std::size_t b = 0; b < sizeof(T); ++b)
    out->push_back(static_cast<std::uint8_t>(v >> (8 * b)));
}

// Embeds JSON in a <script> element: "</" would end the element early.
std::string ScriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t k = 0; k < json.size(); ++k) {
    if (json[k] == '<' && k + 1 < json.size() && json[k + 1] == '/') {
      out += "<\\/";
      ++k;
    } else {
      out += json[k];
    }
  }
  return out;
}

std::string Fill(std::string_view page, const std::string& data) {
  static constexpr std::string_view kMark = "/*TOPOCOVER_DATA*/";
  const std::size_t at = page.find(kMark);
  std::string out(page.substr(0, at));
  out += ScriptSafe(data);
  out += page.substr(at + kMark.size());
  return out;
}

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}
  std::optional<Error> error;

  const nlohmann::json* Get(const nlohmann::json& obj, const char* key,
                            nlohmann::json::value_t type, const char* what) {
    if (error) return nullptr;
    const auto it = obj.find(key);
    const bool ok =
        it != obj.end() &&
        (it->type() == type ||
         (type == nlohmann::json::value_t::number_float && it->is_number()) ||
         (type == nlohmann::json::value_t::number_integer && it->is_number_integer()));
    if (!ok) {
      error =
          Error{std::string("run.json: '") + key + "' is missing or not " + what +
                    " (files from `topocover sim --out` have it; re-run the simulation "
                    "if this one is older)",
                source_};
      return nullptr;
    }
    return &*it;
  }

 private:
  const std::string& source_;
};

}  // namespace

Result<std::string> BuildRunReport(const nlohmann::json& run, const std::string& source) {
  using VT = nlohmann::json::value_t;
  if (!run.is_object()) return Error{"run.json: not a JSON object", source};
  Reader r(source);
  const nlohmann::json* world = r.Get(run, "world", VT::object, "an object");
  const nlohmann::json* trace = r.Get(run, "trace", VT::array, "an array");
  if (r.error) return *r.error;
  const nlohmann::json* width = r.Get(*world, "width", VT::number_integer, "an integer");
  const nlohmann::json* height =
      r.Get(*world, "height", VT::number_integer, "an integer");
  const nlohmann::json* cells = r.Get(*world, "cells", VT::string, "a string");
  if (r.error) return *r.error;
  const long long w = width->get<long long>(), h = height->get<long long>();
  if (w < 1 || h < 1 || w > 65535 || h > 65535) {
    return Error{"run.json: world size " + std::to_string(w) + " x " + std::to_string(h) +
                     " is out of range",
                 source};
  }
  if (trace->empty()) return Error{"run.json: 'trace' is empty", source};

  std::vector<std::uint8_t> xs, ys, hs, ss, bs, steps;
  std::map<std::string, int> state_index, behaviour_index;
  std::vector<std::string> states, behaviours;
  auto index = [](std::map<std::string, int>& idx, std::vector<std::string>& names,
                  const std::string& name) {
    auto [it, added] = idx.emplace(name, static_cast<int>(names.size()));
    if (added) names.push_back(name);
    return static_cast<std::uint8_t>(it->second);
  };
  std::size_t n = 0;
  for (const nlohmann::json& t : *trace) {
    const std::string at = "trace[" + std::to_string(n) + "]";
    if (!t.is_object() || !t.contains("x") || !t.contains("y") || !t.contains("step") ||
        !t["x"].is_number_integer() || !t["y"].is_number_integer() ||
        !t["step"].is_number_integer()) {
      return Error{"run.json: " + at + " needs integer 'x', 'y' and 'step'", source};
    }
    const long long x = t["x"].get<long long>(), y = t["y"].get<long long>();
    if (x < 0 || y < 0 || x >= w || y >= h) {
      return Error{"run.json: " + at + " is outside the world", source};
    }
    AppendLittleEndian(&xs, static_cast<std::uint16_t>(x));
    AppendLittleEndian(&ys, static_cast<std::uint16_t>(y));
    AppendLittleEndian(&steps, static_cast<std::uint32_t>(t["step"].get<long long>()));
    const std::string heading = t.value("heading", "N");
    const std::size_t hk =
        std::string_view("NESW").find(heading.empty() ? '?' : heading[0]);
    hs.push_back(static_cast<std::uint8_t>(hk == std::string_view::npos ? 0 : hk));
    ss.push_back(index(state_index, states, t.value("state", "")));
    bs.push_back(index(behaviour_index, behaviours, t.value("behaviour", "")));
    if (states.size() > 255 || behaviours.size() > 255) {
      return Error{"run.json: more than 255 distinct states or behaviours", source};
    }
    ++n;
  }

  nlohmann::json data;
  data["meta"] = {{"env", run.value("env", "")},
                  {"planner", run.value("planner", "")},
                  {"sensor_range", run.value("sensor_range", 0.0)},
                  {"width", w},
                  {"height", h}};
  data["cells"] = *cells;
  data["trace"] = {
      {"n", n},          {"x", Base64(xs)}, {"y", Base64(ys)},      {"h", Base64(hs)},
      {"s", Base64(ss)}, {"b", Base64(bs)}, {"step", Base64(steps)}};
  data["names"] = {{"state", states}, {"behaviour", behaviours}};
  data["map"] = nullptr;
  if (const auto m = run.find("map"); m != run.end() && m->is_object()) {
    nlohmann::json nodes = nlohmann::json::array();
    for (const nlohmann::json& node : m->value("nodes", nlohmann::json::array())) {
      nodes.push_back({node.value("tag", 0), node.value("x", 0.0), node.value("y", 0.0)});
    }
    nlohmann::json events = nlohmann::json::array();
    for (const nlohmann::json& e : run.value("map_events", nlohmann::json::array())) {
      events.push_back({e.value("step", 0LL), e.value("op", ""), e.value("tag", 0),
                        e.value("other", 0), e.value("kind", "")});
    }
    data["map"] = {{"nodes", std::move(nodes)}, {"events", std::move(events)}};
  }
  return Fill(kViewerHtml, data.dump());
}

std::string BuildEditorPage(std::string_view env_text, std::string_view name,
                            bool can_run) {
  const nlohmann::json data = {
      {"text", std::string(env_text)}, {"name", std::string(name)}, {"can_run", can_run}};
  return Fill(kEditorHtml, data.dump());
}

}  // namespace topocover::cli
