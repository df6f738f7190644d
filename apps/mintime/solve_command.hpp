#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace mintime::cli {

/// Adds `solve <problem.yaml>`; the returned function runs it and gives the exit code (-1 when the
/// subcommand was not chosen).
std::function<int()> add_solve_command(CLI::App& app);

/// Exit codes of `mintime solve` beyond those of mintime::exit_code(Status) (10 + status).
inline constexpr int kExitChecksFailed = 5;  ///< converged, but the independent checks failed

}  // namespace mintime::cli
