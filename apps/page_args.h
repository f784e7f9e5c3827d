// What `topocover view` and `topocover edit` share: a browser page written to a file,
// served on 127.0.0.1, or both.
#pragma once

#include <iostream>
#include <string>

namespace topocover::cli {

struct PageArgs {
  std::string input;  // run.json for view, an environment file for edit
  std::string out;    // the page as one self-contained HTML file
  bool serve = false;
  int port = 8080;  // for serve; 0: any free port
  bool IsValid() const { return !out.empty() || serve; }
};

inline int Fail(const char* command, int code, const std::string& message) {
  std::cerr << "topocover " << command << ": " << message << "\n";
  return code;
}

}  // namespace topocover::cli
