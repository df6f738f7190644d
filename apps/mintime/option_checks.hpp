#pragma once

// The checks of the commands' options whose values CLI11's own validators would let through
// (an empty path, NaN) or reject with an unreadable range.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace mintime::cli {

/// A path option given must name something: an empty one would silently mean "not given".
inline CLI::Validator non_empty_path() {
  return CLI::Validator(
      [](std::string& value) {
        return value.empty() ? std::string("expected a path, got an empty one") : std::string();
      },
      "PATH");
}

/// A duration in seconds: a decimal number > 0 (as a problem file takes it: no hexadecimal, no
/// spaces), written whole, within the range of doubles (no overflow or underflow).
inline CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& value) {
        const bool decimal =
            !value.empty() && value.find_first_not_of("0123456789.eE+-") == std::string::npos;
        char* end = nullptr;
        errno = 0;
        const double v = decimal ? std::strtod(value.c_str(), &end) : 0.0;
        const bool whole = decimal && end == value.c_str() + value.size() && errno != ERANGE;
        return whole && std::isfinite(v) && v > 0.0
                   ? std::string()
                   : "expected a finite number of seconds > 0, got '" + value + "'";
      },
      "SECONDS");
}

}  // namespace mintime::cli
