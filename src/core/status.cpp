#include "mintime/core/status.hpp"

namespace mintime {

std::string_view to_string(Status status) {
  switch (status) {
    case Status::success:
      return "success";
    case Status::max_iterations:
      return "max_iterations";
    case Status::max_steps:
      return "max_steps";
    case Status::step_size_underflow:
      return "step_size_underflow";
    case Status::not_settled:
      return "not_settled";
    case Status::not_converged:
      return "not_converged";
    case Status::numerical_failure:
      return "numerical_failure";
    case Status::mesh_limit:
      return "mesh_limit";
  }
  return "unknown";
}

int exit_code(Status status) {
  // 1 is kept for misuse (InvalidArgument) and 2 for command-line parse errors.
  return status == Status::success ? 0 : 10 + static_cast<int>(status);
}

}  // namespace mintime
