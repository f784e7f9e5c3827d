#include "topocover/khepera/serial_transport.h"

#include "topocover/khepera/trial_log.h"

#include <boost/asio.hpp>
#include <fmt/core.h>

#include <cctype>
#include <chrono>

namespace topocover::khepera {

namespace asio = boost::asio;

namespace {
double NowS() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

struct SerialTransport::Impl {
  asio::io_context io;
  asio::serial_port port{io};
  asio::streambuf buffer;
};

bool SerialOptions::IsValid(std::string* error) const {
  bool baud_ok = false;
  for (int b : {9600, 19200, 38400, 57600, 115200}) baud_ok = baud_ok || baud == b;
  if (!baud_ok) {
    if (error) *error = "the baud rate must be 9600, 19200, 38400, 57600 or 115200";
    return false;
  }
  if (!(timeout_s > 0) || retries < 0 || retries > 100) {
    if (error) *error = "timeout must be positive and retries 0 to 100";
    return false;
  }
  return true;
}

SerialTransport::SerialTransport() : impl_(std::make_unique<Impl>()) {}
SerialTransport::~SerialTransport() {
  boost::system::error_code ec;
  if (impl_) impl_->port.close(ec);
}

Result<std::unique_ptr<SerialTransport>> SerialTransport::Open(
    const std::string& port, const SerialOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Error{why, port};
  std::unique_ptr<SerialTransport> t(new SerialTransport());
  t->options_ = options;
  t->port_ = port;
  boost::system::error_code ec;
  t->impl_->port.open(port, ec);
  if (ec) return Error{"cannot open the serial port: " + ec.message(), port};
  using sp = asio::serial_port_base;
  // Parity and modem lines do not exist on a pty; the settings that do are set,
  // and a failure to set one is reported.
  t->impl_->port.set_option(sp::baud_rate(static_cast<unsigned>(options.baud)), ec);
  if (ec) return Error{"cannot set the baud rate: " + ec.message(), port};
  t->impl_->port.set_option(sp::character_size(8), ec);
  t->impl_->port.set_option(sp::stop_bits(sp::stop_bits::two), ec);
  t->impl_->port.set_option(sp::flow_control(sp::flow_control::none), ec);
  t->impl_->port.set_option(sp::parity(sp::parity::none), ec);
  t->opened_at_s_ = NowS();
  return t;
}

Result<std::string> SerialTransport::Exchange(const std::string& command) {
  if (command.empty() || !std::isupper(static_cast<unsigned char>(command[0]))) {
    return Error{"a command starts with an upper-case letter", port_};
  }
  const double t0 = NowS();
  const long long dropped = stats_.dropped_lines;
  int attempts = 0;
  Result<std::string> r = ExchangeOnce(command, &attempts);
  if (observer_) {
    ExchangeRecord rec;
    rec.command = command.substr(0, command.find('\r'));
    if (r) {
      rec.reply = *r;
    } else {
      rec.error = r.error().message;
    }
    rec.start_s = t0 - opened_at_s_;
    rec.duration_s = NowS() - t0;
    rec.attempts = attempts;
    rec.dropped_lines = stats_.dropped_lines - dropped;
    observer_(rec);
  }
  return r;
}

Result<std::string> SerialTransport::ExchangeOnce(const std::string& command,
                                                  int* attempts) {
  ++stats_.commands;
  const char expected =
      static_cast<char>(std::tolower(static_cast<unsigned char>(command[0])));
  Impl& im = *impl_;
  // Lines that came but were not the reply (garbage, a stale reply): the last kept to
  // tell a garbled link from a silent one.
  long long wrong_lines = 0;
  std::string last_wrong;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    *attempts = attempt + 1;
    if (attempt > 0) ++stats_.retries;
    boost::system::error_code ec;
    asio::write(im.port, asio::buffer(command), ec);
    if (ec) return Error{"disconnected while sending (" + ec.message() + ")", port_};
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(options_.timeout_s));
    while (true) {
      // One line, or the deadline: an async read bounded by run_until.
      boost::system::error_code read_ec;
      std::size_t n = 0;
      bool done = false;
      asio::async_read_until(im.port, im.buffer, '\n',
                             [&](const boost::system::error_code& e, std::size_t bytes) {
                               read_ec = e;
                               n = bytes;
                               done = true;
                             });
      im.io.restart();
      im.io.run_until(deadline);
      if (!done) {
        im.port.cancel(ec);
        im.io.restart();
        im.io.run();  // let the cancelled read finish
        ++stats_.timeouts;
        break;  // retry
      }
      if (read_ec) {
        return Error{"disconnected (" + read_ec.message() + ")", port_};
      }
      std::string line(
          asio::buffers_begin(im.buffer.data()),
          asio::buffers_begin(im.buffer.data()) + static_cast<std::ptrdiff_t>(n));
      im.buffer.consume(n);
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r'))
        line.pop_back();
      if (!line.empty() && line[0] == expected) return line;
      ++stats_.dropped_lines;  // garbage or a stale reply: resynchronise
      ++wrong_lines;
      last_wrong = line;
    }
  }
  const std::string asked = command.substr(0, command.find('\r'));
  const std::string tries = std::to_string(options_.retries + 1) + " attempts of " +
                            fmt::format("{:g}", options_.timeout_s) + " s";
  if (wrong_lines > 0) {
    return Error{"no valid reply to '" + asked + "' after " + tries + ": " +
                     std::to_string(wrong_lines) +
                     " lines came that were not its reply (garbled or another "
                     "command's; the last: '" +
                     Printable(last_wrong.substr(0, 60)) + "')",
                 port_};
  }
  return Error{"no reply to '" + asked + "' after " + tries, port_};
}

}  // namespace topocover::khepera
