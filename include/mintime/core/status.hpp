#pragma once

#include <string_view>

namespace mintime {

/// Outcome of a numerical computation. Misuse is not a status: it throws InvalidArgument.
enum class Status {
  success,              ///< converged / completed as asked
  max_iterations,       ///< an iteration or evaluation budget ran out first
  max_steps,            ///< the integrator's step budget ran out before the end time
  step_size_underflow,  ///< the integrator could not meet its tolerance with a representable step
  not_settled,          ///< the response left the tolerance band after the last simulated instant
  not_converged,        ///< an iterative method stopped without meeting its tolerance
  numerical_failure,    ///< NaN or infinity appeared
  mesh_limit,           ///< a collocation mesh would need more nodes than allowed
};

/// Stable lower-case name of a status, e.g. "not_settled".
std::string_view to_string(Status status);

/// Exit code the command-line tool uses for a status: 0 for success, distinct non-zero otherwise.
int exit_code(Status status);

}  // namespace mintime
