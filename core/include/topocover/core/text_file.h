// A whole file as text, read or written at once; errors name the file.
#pragma once

#include "topocover/core/error.h"

#include <string>

namespace topocover {

// `what` says what the file is in the error ("cannot open the run file").
Result<std::string> ReadTextFile(const std::string& path, const std::string& what);
// Creates or replaces the file; an error when it cannot be written whole.
Status WriteTextFile(const std::string& path, const std::string& text);

}  // namespace topocover
