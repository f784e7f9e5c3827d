#include "http_serve.h"

#include <boost/asio.hpp>
#include <fmt/core.h>

#include <array>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <sstream>

namespace topocover::cli {
namespace {

namespace asio = boost::asio;
using asio::ip::tcp;

constexpr std::size_t kMaxBody = 64 * 1024 * 1024;

std::string StatusText(int status) {
  switch (status) {
    case 200:
      return "OK";
    case 400:
      return "Bad Request";
    case 404:
      return "Not Found";
    case 413:
      return "Payload Too Large";
    default:
      return "Error";
  }
}

void Answer(tcp::socket& socket, const HttpHandler& handler) {
  asio::streambuf buf;
  boost::system::error_code ec;
  asio::read_until(socket, buf, "\r\n\r\n", ec);
  if (ec) return;
  std::istream in(&buf);
  std::string method, path, version, line;
  in >> method >> path >> version;
  std::getline(in, line);
  std::size_t length = 0;
  while (std::getline(in, line) && line != "\r") {
    const std::string lower = [&] {
      std::string s = line;
      for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return s;
    }();
    if (lower.rfind("content-length:", 0) == 0) length = std::stoul(line.substr(15));
  }
  HttpReply reply;
  std::string body;
  if (length > kMaxBody) {
    reply = {413, "text/plain", "request too large"};
  } else {
    body.assign(std::istreambuf_iterator<char>(in), {});
    if (body.size() < length) {
      std::string rest(length - body.size(), '\0');
      asio::read(socket, asio::buffer(rest), ec);
      if (ec) return;
      body += rest;
    }
    reply = handler(method, path, body);
  }
  std::ostringstream head;
  head << "HTTP/1.1 " << reply.status << " " << StatusText(reply.status) << "\r\n"
       << "Content-Type: " << reply.content_type << "\r\n"
       << "Content-Length: " << reply.body.size() << "\r\n"
       << "Cache-Control: no-store\r\nConnection: close\r\n\r\n";
  const std::string h = head.str();
  const std::array<asio::const_buffer, 2> out{asio::buffer(h), asio::buffer(reply.body)};
  asio::write(socket, out, ec);
  socket.shutdown(tcp::socket::shutdown_both, ec);
}

}  // namespace

Status ServeLocal(int port, const HttpHandler& handler) {
  if (port < 0 || port > 65535) {
    return Error{"port must be 0 to 65535, got " + std::to_string(port), "--port"};
  }
  try {
    asio::io_context io;
    tcp::acceptor acceptor(io);
    const tcp::endpoint at(asio::ip::address_v4::loopback(),
                           static_cast<unsigned short>(port));
    boost::system::error_code ec;
    acceptor.open(at.protocol(), ec);
    if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
    if (!ec) acceptor.bind(at, ec);
    if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
    if (ec) {
      return Error{
          "cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + ec.message(),
          "--port"};
    }
    fmt::print("serving on http://127.0.0.1:{}/ (Ctrl-C to stop)\n",
               acceptor.local_endpoint().port());
    std::fflush(stdout);
    asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code&, int) { io.stop(); });
    std::function<void()> accept = [&] {
      acceptor.async_accept(
          [&](const boost::system::error_code& error, tcp::socket socket) {
            if (!error) Answer(socket, handler);
            accept();
          });
    };
    accept();
    io.run();
  } catch (const std::exception& e) {
    return Error{std::string("server: ") + e.what(), "--serve"};
  }
  return OkStatus();
}

}  // namespace topocover::cli
