// What the fuzz targets share: the input as text, and as a file for the readers that
// take a path (one file per process, rewritten for each input).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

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

}  // namespace topocover::fuzz
