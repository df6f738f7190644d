#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace mintime {

/// Thrown for misuse before any numerics start: wrong sizes, non-physical parameters, NaN,
/// bounds in the wrong order, unknown keys. The message names the field, what was expected and
/// what arrived.
class InvalidArgument : public std::invalid_argument {
 public:
  explicit InvalidArgument(const std::string& message) : std::invalid_argument(message) {}
};

/// Thrown when a result cannot be written (file system errors); numerical outcomes are never
/// reported this way.
class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& message) : std::runtime_error(message) {}
};

namespace check {

/// value must be finite; `field` names it in the message.
void finite(std::string_view field, double value);
/// value must be finite and > 0.
void positive(std::string_view field, double value);
/// value must be finite and >= 0.
void non_negative(std::string_view field, double value);
/// value must be finite and non-zero.
void non_zero(std::string_view field, double value);
/// lower < upper, both finite.
void ordered(std::string_view field, double lower, double upper);
/// Throws the InvalidArgument of size() for a size that differs from `expected`.
[[noreturn]] void size_mismatch(std::string_view field, long expected, long actual);
/// A container or vector size must equal `expected`. Inline: models check sizes on every
/// evaluation, and the comparison costs less than the call.
inline void size(std::string_view field, long expected, long actual) {
  if (expected != actual) size_mismatch(field, expected, actual);
}

}  // namespace check
}  // namespace mintime
