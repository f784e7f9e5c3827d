#include "topocover/core/text_file.h"

#include <unistd.h>

#include <filesystem>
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
  const std::filesystem::path target(path);
  std::filesystem::path temp = target;
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp-";
  name += std::to_string(getpid());
  temp.replace_filename(name);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{"cannot write", path};
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      return Error{"write failed", path};
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, target, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    return Error{"cannot write: " + ec.message(), path};
  }
  return OkStatus();
}

}  // namespace topocover
