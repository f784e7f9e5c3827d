// The browser views' local server: answers on 127.0.0.1, within its limits, and no
// client holds up another.
#include "local_server.h"

#include <boost/asio.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

namespace topocover::cli {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

// A server on a free port, run on its own thread for the test's length.
class Running {
 public:
  explicit Running(LocalServerOptions options = {}) {
    auto s = LocalServer::Listen(options,
                                 [](const std::string& method, const std::string& path,
                                    const std::string& body) -> HttpReply {
                                   if (IsPageRequest(method, path))
                                     return {200, "text/html", "<p>page</p>"};
                                   if (method == "POST" && path == "/echo")
                                     return {200, "text/plain", body};
                                   return NotFound();
                                 });
    EXPECT_TRUE(s.ok()) << s.error().ToString();
    server_ = std::move(*s);
    thread_ = std::thread([this] { server_->Run(false); });
  }
  ~Running() {
    server_->Stop();
    thread_.join();
  }
  int port() const { return server_->port(); }

 private:
  std::unique_ptr<LocalServer> server_;
  std::thread thread_;
};

tcp::socket Connect(asio::io_context& io, int port) {
  tcp::socket socket(io);
  socket.connect({asio::ip::address_v4::loopback(), static_cast<unsigned short>(port)});
  return socket;
}

// Sends `request` and reads until the server closes the connection.
std::string Exchange(int port, const std::string& request) {
  asio::io_context io;
  tcp::socket socket = Connect(io, port);
  asio::write(socket, asio::buffer(request));
  std::string reply;
  boost::system::error_code ec;
  asio::read(socket, asio::dynamic_buffer(reply), ec);
  return reply;
}

TEST(LocalServer, AnswersThePageAndNotFoundOtherwise) {
  Running server;
  const std::string page = Exchange(server.port(), "GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(page.rfind("HTTP/1.1 200", 0), 0u) << page;
  EXPECT_NE(page.find("<p>page</p>"), std::string::npos);
  EXPECT_NE(page.find("Cache-Control: no-store"), std::string::npos);
  const std::string other = Exchange(server.port(), "GET /x HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(other.rfind("HTTP/1.1 404", 0), 0u) << other;
}

TEST(LocalServer, ReadsARequestBody) {
  Running server;
  const std::string reply = Exchange(
      server.port(), "POST /echo HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\n\r\nhello");
  EXPECT_EQ(reply.rfind("HTTP/1.1 200", 0), 0u) << reply;
  EXPECT_EQ(reply.substr(reply.size() - 5), "hello");
}

TEST(LocalServer, AMalformedRequestIsAnswered400) {
  Running server;
  const std::string reply = Exchange(server.port(), "NOT HTTP AT ALL\r\n\r\n");
  EXPECT_EQ(reply.rfind("HTTP/1.1 400", 0), 0u) << reply;
}

TEST(LocalServer, ABodyOverTheLimitIsAnswered413) {
  LocalServerOptions o;
  o.max_body_bytes = 100;
  Running server(o);
  const std::string reply = Exchange(
      server.port(), "POST /echo HTTP/1.1\r\nHost: x\r\nContent-Length: 1000\r\n\r\n" +
                         std::string(1000, 'a'));
  EXPECT_EQ(reply.rfind("HTTP/1.1 413", 0), 0u) << reply;
}

TEST(LocalServer, ASlowClientDoesNotHoldUpAnother) {
  LocalServerOptions o;
  o.request_timeout_s = 2.0;
  Running server(o);
  asio::io_context io;
  // Connected, half a request sent, then silent.
  tcp::socket slow = Connect(io, server.port());
  asio::write(slow, asio::buffer(std::string("GET / HTTP/1.1\r\nHo")));
  const auto t0 = Clock::now();
  const std::string page = Exchange(server.port(), "GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  const double waited = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_EQ(page.rfind("HTTP/1.1 200", 0), 0u) << page;
  EXPECT_LT(waited, 1.0);
  // ... and the slow one is dropped once its time is up.
  std::string rest;
  boost::system::error_code ec;
  asio::read(slow, asio::dynamic_buffer(rest), ec);
  const double dropped = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_TRUE(ec) << "the connection was closed";
  EXPECT_GT(dropped, 1.5);
  EXPECT_LT(dropped, 5.0);
}

TEST(LocalServer, ListensOnTheLoopbackOnly) {
  Running server;
  asio::io_context io;
  // The machine's other addresses: none reaches the server.
  tcp::resolver resolver(io);
  boost::system::error_code ec;
  const auto hosts = resolver.resolve(asio::ip::host_name(), "", ec);
  for (const auto& h : hosts) {
    const asio::ip::address a = h.endpoint().address();
    if (a.is_loopback() || !a.is_v4()) continue;
    tcp::socket s(io);
    s.connect({a, static_cast<unsigned short>(server.port())}, ec);
    EXPECT_TRUE(ec) << "reached on " << a.to_string();
  }
}

TEST(LocalServer, BadOptionsAreRefused) {
  LocalServerOptions o;
  o.port = 70000;
  auto s = LocalServer::Listen(o, [](auto&, auto&, auto&) { return HttpReply{}; });
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("port"), std::string::npos);
  o = {};
  o.request_timeout_s = 0;
  EXPECT_FALSE(
      LocalServer::Listen(o, [](auto&, auto&, auto&) { return HttpReply{}; }).ok());
}

}  // namespace
}  // namespace topocover::cli
