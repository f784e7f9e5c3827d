// HTTP requests, as the browser views' and the live monitor's server reads them
// (local_server.h): each input is sent raw on a connection of its own to a server on
// 127.0.0.1, which must answer or close; then a plain request must still get its page
// (the server goes on serving whatever came before). A server that stops answering is
// a finding (abort).
#include "local_server.h"
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace {

using topocover::cli::HttpReply;
using topocover::cli::LocalServer;

struct Served {
  std::unique_ptr<LocalServer> server;
  std::thread thread;
  int port = 0;
  ~Served() {
    if (server) server->Stop();
    if (thread.joinable()) thread.join();
  }
};

Served& Server() {
  static Served s;
  if (s.server) return s;
  topocover::cli::LocalServerOptions o;
  o.request_timeout_s = 0.5;
  o.max_body_bytes = 1 << 16;
  o.max_header_bytes = 4096;
  auto listening = LocalServer::Listen(
      o, [](const std::string& method, const std::string& path, const std::string& body) {
        if (topocover::cli::IsPageRequest(method, path))
          return HttpReply{200, "text/plain", "page"};
        if (path == "/events") {
          HttpReply r;
          r.events = [] { return std::optional<std::string>("tick"); };
          r.event_interval_s = 0.01;
          return r;
        }
        return HttpReply{200, "text/plain", std::to_string(body.size())};
      });
  if (!listening) std::abort();
  s.server = std::move(*listening);
  s.port = s.server->port();
  s.thread = std::thread([srv = s.server.get()] { srv->Run(false); });
  return s;
}

// Sends `bytes` on a new connection, ends its writing side, and reads what comes back
// until the server closes, 64 KB have come, or a second has passed (an event stream
// goes on until the client leaves).
std::string Exchange(int port, const std::string& bytes) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) std::abort();
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval tv{1, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  std::string reply;
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    for (std::size_t sent = 0; sent < bytes.size();) {
      const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) break;
      sent += static_cast<std::size_t>(n);
    }
    shutdown(fd, SHUT_WR);
    char buf[4096];
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (reply.size() < 65536 && std::chrono::steady_clock::now() < deadline) {
      const ssize_t n = recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      reply.append(buf, static_cast<std::size_t>(n));
    }
  }
  close(fd);
  return reply;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Served& s = Server();
  Exchange(s.port, std::string(reinterpret_cast<const char*>(data), size));
  const std::string page = Exchange(s.port, "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  if (page.find(" 200 ") == std::string::npos || page.find("page") == std::string::npos)
    std::abort();  // the server no longer answers
  return 0;
}
