// A minimal HTTP/1.1 server on 127.0.0.1 only, for the browser views' --serve:
// one connection at a time, each answered and closed. Runs until SIGINT or SIGTERM.
#pragma once

#include "topocover/core/error.h"

#include <functional>
#include <string>

namespace topocover::cli {

struct HttpReply {
  int status = 200;
  std::string content_type = "text/html; charset=utf-8";
  std::string body;
};

using HttpHandler = std::function<HttpReply(
    const std::string& method, const std::string& path, const std::string& body)>;

// A request for the page itself (GET / or /index.html).
inline bool IsPageRequest(const std::string& method, const std::string& path) {
  return method == "GET" && (path == "/" || path == "/index.html");
}

inline HttpReply NotFound() { return {404, "text/plain", "not found"}; }

// Serves on 127.0.0.1:`port` (0 = any free port). Prints the URL once listening.
Status ServeLocal(int port, const HttpHandler& handler);

}  // namespace topocover::cli
