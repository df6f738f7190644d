#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace mintime::cli {

/// Adds `reproduce <paper>`; the returned function runs it and gives the exit code.
std::function<int()> add_reproduce_command(CLI::App& app);

}  // namespace mintime::cli
