// A value inside a JSON document by a dotted path: "C", "time_to_coverage.90",
// "C_interval.0" (an array's element by its index).
#pragma once

#include <nlohmann/json.hpp>

#include <string_view>

namespace topocover::report {

// The value, or nullptr where the path leads nowhere.
const nlohmann::json* JsonAt(const nlohmann::json& doc, std::string_view path);

}  // namespace topocover::report
