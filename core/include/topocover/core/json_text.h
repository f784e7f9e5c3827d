// JSON as text for the files and streams the suite writes. Strings that came from
// outside (paths, names, the words of an error) may hold bytes that are not UTF-8,
// which JSON cannot carry: they are written as U+FFFD, where nlohmann's own dump
// would throw and lose the whole file.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace topocover {

// `j` as JSON text: compact with indent -1, else pretty with that many spaces.
inline std::string JsonText(const nlohmann::json& j, int indent = -1) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace topocover
