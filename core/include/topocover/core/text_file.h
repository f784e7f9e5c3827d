// A whole file as text, read or written at once; errors name the file.
#pragma once

#include "topocover/core/error.h"

#include <string>

namespace topocover {

// `what` says what the file is in the error ("cannot open the run file").
Result<std::string> ReadTextFile(const std::string& path, const std::string& what);
// Creates or replaces the file (any bytes) so that it is never seen torn: the bytes
// go to a temporary file beside it, which is then renamed over it. A process killed
// at any moment leaves the previous file or the new one, whole (and at worst a
// temporary `.<name>.tmp-<pid>` beside them). An error when it cannot be written whole.
Status WriteTextFile(const std::string& path, const std::string& text);

}  // namespace topocover
