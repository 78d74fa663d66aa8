#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <variant>

namespace twh {

/// A failure a user can act on: the file, the line (0 when the problem is not tied to a
/// line) and what was expected. Errors cross module boundaries as values, never as
/// exceptions escaping into the GUI.
struct Error {
  std::string file;
  std::size_t line = 0;
  std::string message;

  /// "file:line: message", "file: message" without a line, or the message alone.
  std::string text() const {
    std::string out = file;
    if (line > 0) {
      out += ':';
      out += std::to_string(line);
    }
    if (!out.empty()) out += ": ";
    return out + message;
  }
};

/// Either a value or an Error. Access to the wrong alternative throws
/// std::bad_variant_access, which is a programming error, not an input error.
template <class T> class Result {
public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { return std::get<1>(state_); }

private:
  std::variant<T, Error> state_;
};

/// Success without a value, for operations that only can fail (writing a file).
struct Done {};

} // namespace twh
