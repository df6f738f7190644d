#include "mintime/solve/solve_problem.hpp"

#include <chrono>
#include <cmath>

namespace mintime::solve {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// NaN-safe "value <= limit".
bool within(double value, double limit) {
  return std::isfinite(value) && value <= limit;
}

}  // namespace

SolveOutcome solve_problem(BuiltProblem& built) {
  SolveOutcome out;
  if (built.trivial()) {
    // Nothing to move: the minimum time is 0 whatever the dynamics; no BVP is posed.
    out.status = Status::success;
    out.trivial = true;
    out.message = "the target equals the start: T = 0 s, nothing to solve";
    out.solution.status = Status::success;
    out.solution.message = out.message;
    return out;
  }
  const auto start = std::chrono::steady_clock::now();
  out.solution = built.fixed_final_time > 0.0
                     ? indirect::solve_minimum_energy(*built.dynamics, built.problem,
                                                      built.fixed_final_time, built.options)
                     : indirect::solve_time_energy(*built.dynamics, built.problem, built.options);
  out.solve_seconds = seconds_since(start);
  out.status = out.solution.status;
  out.message = out.solution.message;
  if (out.status != Status::success || out.solution.bvp.mesh.size() < 2) return out;

  const auto check_start = std::chrono::steady_clock::now();
  out.checks = indirect::check_solution(*built.dynamics, built.problem, out.solution);
  out.check_seconds = seconds_since(check_start);
  out.checked = true;
  const io::ProblemChecks& limit = built.check_limits;
  out.checks_passed = within(out.checks.final_state_error, limit.final_state_error) &&
                      within(out.checks.max_abs_hamiltonian, limit.hamiltonian) &&
                      within(out.checks.max_minimum_condition_violation, limit.minimum_condition);
  if (!out.checks_passed) out.message += "; the solution fails its independent checks (see checks)";
  return out;
}

}  // namespace mintime::solve
