// Reads the plain-text environment format (docs/environment-format.md). Every
// error names the source, the 1-based line and column, and what was expected.
#pragma once

#include "topocover/core/error.h"
#include "topocover/environment/environment.h"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace topocover {

// `source` names the text in errors (a path, or "embedded:default").
Result<Environment> ParseEnvironment(std::string_view text, const std::string& source);

// Reads and parses a file; an unreadable file is an Error naming it.
Result<Environment> LoadEnvironmentFile(const std::string& path);

// Writes the text format. ParseEnvironment(WriteEnvironment(env)) == env: numbers
// are written in their shortest exact (round-trip) decimal form.
std::string WriteEnvironment(const Environment& env);

// The environment as JSON: units ("mm" or "cells"), width, height, shapes (lines
// x0 y0 x1 y1, circles cx cy r) and its canonical text.
nlohmann::json EnvironmentJson(const Environment& env);

}  // namespace topocover
