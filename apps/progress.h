// The progress line of long commands: redrawn in place on a terminal, silent
// otherwise (a log or a pipe gets the summary only).
#pragma once

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <string>

namespace topocover::cli {

inline bool ProgressShown() { return isatty(STDERR_FILENO) != 0; }

// "12 / 300 frames, 640 frames/s, ETA 0 s"; without a total, the count and the rate.
inline void ShowProgress(long long done, long long total, double seconds,
                         const std::string& unit) {
  const double rate = done / std::max(seconds, 1e-9);
  if (total > 0) {
    std::cerr << fmt::format("\r{} / {} {}, {:.0f} {}/s, ETA {:.0f} s   ", done, total,
                             unit, rate, unit, (total - done) / std::max(rate, 1e-9));
  } else {
    std::cerr << fmt::format("\r{} {}, {:.0f} {}/s   ", done, unit, rate, unit);
  }
}

}  // namespace topocover::cli
