#include "topocover/report/json_path.h"

#include <charconv>
#include <string>

namespace topocover::report {

const nlohmann::json* JsonAt(const nlohmann::json& doc, std::string_view path) {
  const nlohmann::json* at = &doc;
  while (true) {
    const std::size_t dot = path.find('.');
    const std::string_view part = path.substr(0, dot);
    if (at->is_object()) {
      const auto it = at->find(std::string(part));
      if (it == at->end()) return nullptr;
      at = &*it;
    } else if (at->is_array()) {
      std::size_t k = 0;
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), k);
      if (ec != std::errc() || end != part.data() + part.size() || k >= at->size())
        return nullptr;
      at = &(*at)[k];
    } else {
      return nullptr;
    }
    if (dot == std::string_view::npos) return at;
    path.remove_prefix(dot + 1);
  }
}

}  // namespace topocover::report
