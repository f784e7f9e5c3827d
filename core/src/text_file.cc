#include "topocover/core/text_file.h"

#include <fstream>
#include <sstream>

namespace topocover {

Result<std::string> ReadTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open " + what, path};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{"cannot read " + what, path};
  return text.str();
}

Status WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{"cannot write", path};
  out << text;
  out.close();
  if (!out) return Error{"write failed", path};
  return OkStatus();
}

}  // namespace topocover
