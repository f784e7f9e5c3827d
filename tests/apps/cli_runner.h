// Runs the built topocover binary as a user would, for the CLI end-to-end tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace topocover::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout, and stderr too when merged
};

inline CliRun Topocover(const std::string& args, bool merge_stderr = true) {
  const std::string command = std::string(TOPOCOVER_BINARY) + " " + args +
                              (merge_stderr ? " 2>&1" : " 2>/dev/null");
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe))
    run.out.append(buf.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace topocover::testing
