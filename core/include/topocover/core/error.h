// Expected failures as values: an Error names what went wrong and where (a file,
// line and column when the failure is in a user's input), and Result<T> carries
// either a value or an Error. Programmer errors are not Errors: they abort.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace topocover {

struct Error {
  // What was wrong and what was expected, in words for the user.
  std::string message;
  // The input the error is in (a path, "embedded:default", "--seed"); may be empty.
  std::string source;
  // 1-based line and column in `source`; 0 when not applicable.
  int line = 0;
  int column = 0;
  // The option of a library call that the error is about (its name in the call's
  // options struct, e.g. "visible_only"), for a command to name the flag that sets
  // it; empty when none is.
  std::string option{};

  // "source:line:column: message", leaving out the parts that are not set.
  std::string ToString() const;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : data_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    assert(ok());
    return std::get<0>(data_);
  }
  T& value() & {
    assert(ok());
    return std::get<0>(data_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(data_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<1>(data_);
  }

 private:
  std::variant<T, Error> data_;
};

// A Result with no value: success, or an Error.
struct Ok {};
using Status = Result<Ok>;
inline Status OkStatus() { return Ok{}; }

}  // namespace topocover
