#pragma once

// The check of the commands' path options (--out, --json).

#include <CLI/CLI.hpp>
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

}  // namespace mintime::cli
