#include "report_html.h"

#include "topocover/report/html.h"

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

std::string Fill(std::string_view page, const std::string& data) {
  static constexpr std::string_view kMark = "/*TOPOCOVER_DATA*/";
  const std::size_t at = page.find(kMark);
  std::string out(page.substr(0, at));
  out += report::ScriptSafe(data);
  out += page.substr(at + kMark.size());
  return out;
}

}  // namespace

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
  data["trace"] = {{"n", run.trace.size()}, {"x", report::Base64(xs)}, {"y", report::Base64(ys)},
                   {"h", report::Base64(hs)},       {"s", report::Base64(ss)}, {"b", report::Base64(bs)},
                   {"step", report::Base64(steps)}};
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
