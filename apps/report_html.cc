#include "report_html.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include <cstdint>
#include <map>
#include <vector>

namespace topocover::cli {
namespace {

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

}  // namespace

std::string Base64(const std::vector<std::uint8_t>& bytes) {
  using namespace boost::archive::iterators;
  using It = base64_from_binary<transform_width<const std::uint8_t*, 6, 8>>;
  std::string out(It(bytes.data()), It(bytes.data() + bytes.size()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

Result<std::string> BuildRunReport(const RunRecord& run) {
  std::vector<std::uint8_t> xs, ys, hs, ss, bs, steps;
  std::map<std::string, int> state_index, behaviour_index;
  std::vector<std::string> states, behaviours;
  auto index = [](std::map<std::string, int>& idx, std::vector<std::string>& names,
                  const std::string& name) {
    auto [it, added] = idx.emplace(name, static_cast<int>(names.size()));
    if (added) names.push_back(name);
    return static_cast<std::uint8_t>(it->second);
  };
  for (const RunTraceStep& t : run.trace) {
    AppendLittleEndian(&xs, static_cast<std::uint16_t>(t.x));
    AppendLittleEndian(&ys, static_cast<std::uint16_t>(t.y));
    AppendLittleEndian(&steps, static_cast<std::uint32_t>(t.step));
    const std::size_t hk =
        std::string_view("NESW").find(t.heading.empty() ? '?' : t.heading[0]);
    hs.push_back(static_cast<std::uint8_t>(hk == std::string_view::npos ? 0 : hk));
    ss.push_back(index(state_index, states, t.state));
    bs.push_back(index(behaviour_index, behaviours, t.behaviour));
    if (states.size() > 255 || behaviours.size() > 255) {
      return Error{"run.json: more than 255 distinct states or behaviours", run.env};
    }
  }

  nlohmann::json data;
  data["meta"] = {{"env", run.env},
                  {"planner", run.planner},
                  {"sensor_range", run.sensor_range},
                  {"width", run.world.width},
                  {"height", run.world.height}};
  data["cells"] = run.world.cells;
  data["trace"] = {{"n", run.trace.size()}, {"x", Base64(xs)}, {"y", Base64(ys)},
                   {"h", Base64(hs)},       {"s", Base64(ss)}, {"b", Base64(bs)},
                   {"step", Base64(steps)}};
  data["names"] = {{"state", states}, {"behaviour", behaviours}};
  data["map"] = nullptr;
  if (run.map) {
    nlohmann::json nodes = nlohmann::json::array();
    for (const RunMapNode& node : run.map->nodes)
      nodes.push_back({node.tag, node.x, node.y});
    nlohmann::json events = nlohmann::json::array();
    for (const RunMapEvent& e : run.map_events)
      events.push_back({e.step, e.op, e.tag, e.other.value_or(0), e.kind});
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
