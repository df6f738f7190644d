#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mintime/core/status.hpp"
#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/solution_samples.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/solve/problem_builder.hpp"

namespace mintime::solve {

/// A solved (or failed) problem with its independent checks.
struct SolveOutcome {
  Status status = Status::not_converged;  ///< the continuation's status
  std::string message;
  bool trivial = false;  ///< target == start: T = 0, nothing solved
  indirect::IndirectSolution solution;
  bool checked = false;  ///< checks were run (only on a converged, non-trivial solution)
  indirect::SolutionChecks checks{};
  bool checks_passed = false;  ///< every check within BuiltProblem::check_limits
  /// Passed on the piecewise integration while the one from the start missed its limit (a motion
  /// unstable open-loop; a warning says so).
  bool unstable_open_loop = false;
  /// Minimum energy: (1/2) int u'Wu dt of the control that drives the guessed path (the arm
  /// models' quintic joint path) where that control is admissible (indirect::path_energy),
  /// computed apart from the solver. A solution that passes its checks and costs more beyond
  /// their numerical error (indirect::dearer_than_path) is an extremal but not the minimum, and a
  /// warning says so.
  std::optional<double> reference_path_energy;
  double solve_seconds = 0.0;  ///< wall-clock time of the continuation [s]
  double check_seconds = 0.0;  ///< wall-clock time of the checks [s]
  /// About the solution, not failures: e.g. a motion that leaves the joints' position or velocity
  /// limits, which are not constraints of the problem.
  std::vector<std::string> warnings;
  /// The solution at BuiltProblem::sample_period, when one is set and the run succeeded (and
  /// the samples are not more than kMaxSamples: otherwise a warning says why there are none).
  std::optional<indirect::SolutionSamples> samples;

  /// Converged and checked within the limits (or trivial).
  bool success() const { return status == Status::success && (trivial || checks_passed); }
};

/// Most samples a run writes (samples.csv, about 100 bytes a value): 10^6 rows at a millisecond
/// is a motion of 1000 s.
inline constexpr std::size_t kMaxSamples = 1'000'000;

/// Runs the continuation (reporting through built.options.progress) and, when it converged, the
/// independent checks of indirect::check_solution against built.check_limits.
SolveOutcome solve_problem(BuiltProblem& built);

}  // namespace mintime::solve
