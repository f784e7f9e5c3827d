#include "topocover/core/error.h"

#include <sstream>

namespace topocover {

std::string Error::ToString() const {
  // A stream rather than string concatenation: GCC 12 warns falsely (-Wrestrict)
  // on `s += ":" + std::to_string(n)`.
  std::ostringstream out;
  if (!source.empty()) {
    out << source;
    if (line > 0) {
      out << ':' << line;
      if (column > 0) out << ':' << column;
    }
    out << ": ";
  }
  out << message;
  return out.str();
}

}  // namespace topocover
