// What the fuzz targets share: the input as text, and as a file for the readers that
// take a path (one file per process, rewritten for each input).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace topocover::fuzz {

inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The input written to a file of its own with extension `ext`; its path.
inline std::string AsFile(const std::uint8_t* data, std::size_t size, const char* ext) {
  const std::string path =
      "/tmp/topocover_fuzz_" + std::to_string(getpid()) + std::string(ext);
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

// The input cut at every `separator` (an input naming several files: a map YAML and
// its image, the frames of a sequence); at most `max_parts`, the last taking the rest.
inline std::vector<std::string> Parts(const std::uint8_t* data, std::size_t size,
                                      std::string_view separator, std::size_t max_parts) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  std::size_t from = 0;
  while (parts.size() + 1 < max_parts) {
    const std::size_t at = all.find(separator, from);
    if (at == std::string_view::npos) break;
    parts.emplace_back(all.substr(from, at - from));
    from = at + separator.size();
  }
  parts.emplace_back(all.substr(from));
  return parts;
}

// A folder of this process's own, emptied: for inputs that are several files.
inline std::filesystem::path FreshFolder() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("topocover_fuzz_" + std::to_string(getpid()));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir, ec);
  return dir;
}

// `bytes` written to `path`.
inline void WriteBytes(const std::filesystem::path& path, const std::string& bytes) {
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    if (!bytes.empty()) std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
}

}  // namespace topocover::fuzz
