// The browser views' --serve and the live trial monitor: an HTTP/1.1 server on
// 127.0.0.1 only (Boost.Beast). Each connection is read asynchronously under a size
// limit and a time limit, then answered and closed, or kept as a stream of
// server-sent events, so a slow or malformed client never holds up the others.
#pragma once

#include "topocover/core/error.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace topocover::cli {

struct HttpReply {
  HttpReply() = default;
  HttpReply(int status_code, std::string type, std::string text)
      : status(status_code), content_type(std::move(type)), body(std::move(text)) {}

  int status = 200;
  std::string content_type = "text/html; charset=utf-8";
  std::string body;
  // Set: a stream of server-sent events (text/event-stream) instead of the body. Every
  // `event_interval_s` the server calls `events` (on its own thread) and sends what it
  // returns as one event (one line: no newline in it), or nothing when it returns
  // nullopt. The next call waits until the last event is written, so a slow client
  // gets fewer events, never a backlog; one that takes none for the request timeout
  // is dropped. The stream ends when the client goes or the server stops.
  std::function<std::optional<std::string>()> events;
  double event_interval_s = 0.25;
};

using HttpHandler = std::function<HttpReply(
    const std::string& method, const std::string& path, const std::string& body)>;

// A request for the page itself (GET / or /index.html).
inline bool IsPageRequest(const std::string& method, const std::string& path) {
  return method == "GET" && (path == "/" || path == "/index.html");
}

inline HttpReply NotFound() { return {404, "text/plain", "not found"}; }

struct LocalServerOptions {
  int port = 0;  // 0: any free port
  // A request's body larger than this is answered 413; its header block larger
  // than `max_header_bytes`, 431.
  std::size_t max_body_bytes = 64 * 1024 * 1024;
  std::size_t max_header_bytes = 16 * 1024;
  // A request must arrive whole within this, and its answer be taken within it;
  // otherwise the connection is closed.
  double request_timeout_s = 30.0;

  bool IsValid(std::string* error) const;
};

class LocalServer {
 public:
  // Listens on 127.0.0.1:`options.port`.
  static Result<std::unique_ptr<LocalServer>> Listen(const LocalServerOptions& options,
                                                     HttpHandler handler);
  ~LocalServer();

  int port() const;
  // Serves until Stop() (from any thread) or, with `stop_on_signals`, SIGINT or
  // SIGTERM.
  void Run(bool stop_on_signals);
  void Stop();

 private:
  struct Impl;
  explicit LocalServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Listens on 127.0.0.1:`port` (0 = any free port), prints the URL, serves until
// SIGINT or SIGTERM.
Status ServeLocal(int port, const HttpHandler& handler);

}  // namespace topocover::cli
