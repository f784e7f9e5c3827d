#include "local_server.h"

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>

namespace topocover::cli {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

// One connection: a request read whole under the limits, answered, closed.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, const LocalServerOptions& options,
          const HttpHandler& handler)
      : stream_(std::move(socket)), options_(options), handler_(handler) {}

  void Start() {
    parser_.emplace();
    parser_->body_limit(options_.max_body_bytes);
    parser_->header_limit(static_cast<std::uint32_t>(options_.max_header_bytes));
    stream_.expires_after(Timeout());
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       self->OnRead(ec);
                     });
  }

 private:
  std::chrono::steady_clock::duration Timeout() const {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options_.request_timeout_s));
  }

  void OnRead(beast::error_code ec) {
    if (ec == http::error::body_limit)
      return Reply({413, "text/plain", "request too large"});
    if (ec == http::error::header_limit)
      return Reply({431, "text/plain", "request header too large"});
    if (ec == beast::error::timeout || ec == http::error::end_of_stream ||
        ec == asio::error::eof || ec == asio::error::connection_reset ||
        ec == asio::error::operation_aborted) {
      return Close();
    }
    if (ec) return Reply({400, "text/plain", "malformed request: " + ec.message()});
    const http::request<http::string_body>& request = parser_->get();
    HttpReply reply;
    try {
      reply = handler_(std::string(request.method_string()),
                       std::string(request.target()), request.body());
    } catch (const std::exception& e) {
      reply = {500, "text/plain", std::string("internal error: ") + e.what()};
    }
    Reply(std::move(reply));
  }

  void Reply(HttpReply reply) {
    if (reply.events) return StartEvents(std::move(reply));
    response_.emplace(static_cast<http::status>(reply.status), 11);
    response_->set(http::field::content_type, reply.content_type);
    response_->set(http::field::cache_control, "no-store");
    response_->keep_alive(false);
    response_->body() = std::move(reply.body);
    response_->prepare_payload();
    stream_.expires_after(Timeout());
    http::async_write(
        stream_, *response_,
        [self = shared_from_this()](beast::error_code, std::size_t) { self->Close(); });
  }

  // Server-sent events: the header, then an event a tick while the client takes them.
  void StartEvents(HttpReply reply) {
    events_ = std::move(reply.events);
    interval_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(std::max(0.01, reply.event_interval_s)));
    timer_.emplace(stream_.get_executor());
    out_ =
        "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: "
        "no-store\r\nConnection: close\r\n\r\n";
    Write();
  }

  void Write() {
    stream_.expires_after(Timeout());
    asio::async_write(stream_, asio::buffer(out_),
                      [self = shared_from_this()](beast::error_code ec, std::size_t) {
                        if (ec) return self->Close();
                        self->stream_.expires_never();
                        self->Tick();
                      });
  }

  void Tick() {
    timer_->expires_after(interval_);
    timer_->async_wait([self = shared_from_this()](beast::error_code ec) {
      if (ec) return self->Close();
      std::optional<std::string> event;
      try {
        event = self->events_();
      } catch (const std::exception&) {
        return self->Close();
      }
      if (!event) return self->Tick();
      self->out_ = "data: " + *event + "\n\n";
      self->Write();
    });
  }

  void Close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    stream_.close();
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  const LocalServerOptions& options_;
  const HttpHandler& handler_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::optional<http::response<http::string_body>> response_;
  // An event stream's.
  std::function<std::optional<std::string>()> events_;
  std::chrono::steady_clock::duration interval_{};
  std::optional<asio::steady_timer> timer_;
  std::string out_;
};

}  // namespace

bool LocalServerOptions::IsValid(std::string* error) const {
  if (port < 0 || port > 65535) {
    if (error) *error = "the port must be 0 to 65535, got " + std::to_string(port);
    return false;
  }
  if (max_body_bytes < 1 || max_header_bytes < 256) {
    if (error)
      *error = "the request limits must be at least 1 byte of body, 256 of header";
    return false;
  }
  if (!(request_timeout_s > 0.0) || !std::isfinite(request_timeout_s)) {
    if (error) *error = "the request timeout must be a positive number of seconds";
    return false;
  }
  return true;
}

struct LocalServer::Impl {
  LocalServerOptions options;
  HttpHandler handler;
  asio::io_context io;
  tcp::acceptor acceptor{io};

  void Accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (!acceptor.is_open()) return;
      if (!ec) std::make_shared<Session>(std::move(socket), options, handler)->Start();
      Accept();
    });
  }
};

LocalServer::LocalServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LocalServer::~LocalServer() = default;

Result<std::unique_ptr<LocalServer>> LocalServer::Listen(
    const LocalServerOptions& options, HttpHandler handler) {
  std::string why;
  if (!options.IsValid(&why)) return Error{why, "local server options"};
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->handler = std::move(handler);
  const tcp::endpoint at(asio::ip::address_v4::loopback(),
                         static_cast<unsigned short>(options.port));
  beast::error_code ec;
  impl->acceptor.open(at.protocol(), ec);
  if (!ec) impl->acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) impl->acceptor.bind(at, ec);
  if (!ec) impl->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    return Error{"cannot listen: " + ec.message(),
                 "127.0.0.1:" + std::to_string(options.port)};
  }
  impl->Accept();
  return std::unique_ptr<LocalServer>(new LocalServer(std::move(impl)));
}

int LocalServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void LocalServer::Run(bool stop_on_signals) {
  std::optional<asio::signal_set> signals;
  if (stop_on_signals) {
    signals.emplace(impl_->io, SIGINT, SIGTERM);
    signals->async_wait([this](const beast::error_code&, int) { impl_->io.stop(); });
  }
  impl_->io.run();
}

void LocalServer::Stop() {
  asio::post(impl_->io, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->io.stop();
  });
}

Status ServeLocal(int port, const HttpHandler& handler) {
  LocalServerOptions options;
  options.port = port;
  Result<std::unique_ptr<LocalServer>> server = LocalServer::Listen(options, handler);
  if (!server) return server.error();
  fmt::print("serving on http://127.0.0.1:{}/ (Ctrl-C to stop)\n", (*server)->port());
  std::fflush(stdout);
  try {
    (*server)->Run(/*stop_on_signals=*/true);
  } catch (const std::exception& e) {
    return Error{e.what(), "local server"};
  }
  return OkStatus();
}

}  // namespace topocover::cli
