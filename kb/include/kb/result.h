// Result<T>: the value-or-error type every public API of the project returns.
//
// Bad input is an expected outcome here (a corrupt zip, an unknown word, an old KB), so it
// travels as a value carrying a message rather than as an exception. C++20 has no
// std::expected, so this is the small subset the project needs: construction from a value or
// from an Error, a truthiness check, and access that aborts on misuse (a bug, not bad input).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace kb {

/// An expected failure: a message for a person, naming the file, line or word and what to do.
struct Error {
  std::string message;
};

/// Builds an Error; reads better at call sites than a brace-init.
inline Error fail(std::string message) { return Error{std::move(message)}; }

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  /// The value. Precondition: ok().
  T& value() & {
    check(ok());
    return std::get<0>(state_);
  }
  const T& value() const& {
    check(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    check(ok());
    return std::get<0>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  /// The error. Precondition: !ok().
  const Error& error() const {
    check(!ok());
    return std::get<1>(state_);
  }

 private:
  static void check(bool condition) {
    if (!condition) {
      std::fputs("kb::Result accessed in the wrong state\n", stderr);
      std::abort();
    }
  }
  std::variant<T, Error> state_;
};

/// A Result without a value: success or an Error.
struct Ok {};
using Status = Result<Ok>;
inline Status ok() { return Ok{}; }

}  // namespace kb
