#pragma once

// The checks of the commands' options whose values CLI11's own validators would let through
// (an empty path, NaN) or reject with an unreadable range.

#include <CLI/CLI.hpp>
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

/// A duration in seconds: a finite number > 0, written whole (no trailing text).
inline CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& value) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        const bool whole = !value.empty() && end == value.c_str() + value.size();
        return whole && std::isfinite(v) && v > 0.0
                   ? std::string()
                   : "expected a finite number of seconds > 0, got '" + value + "'";
      },
      "SECONDS");
}

}  // namespace mintime::cli
