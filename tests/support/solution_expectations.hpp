#pragma once

// The independent checks of an indirect solution asserted in one place.

#include <gtest/gtest.h>

#include "mintime/indirect/solution_checks.hpp"

namespace mintime::testing {

/// Upper limits of indirect::check_solution's three measures (the 1e-6 by default).
struct CheckLimits {
  double final_state_error = 1e-6;
  double hamiltonian = 1e-6;
  double minimum_condition = 1e-6;
};

inline void expect_checks_pass(ocp::DifferentiableDynamics& dynamics,
                               const ocp::TimeEnergyProblem& problem,
                               const indirect::IndirectSolution& solution,
                               const CheckLimits& limits = {}) {
  const indirect::SolutionChecks checks = indirect::check_solution(dynamics, problem, solution);
  EXPECT_LT(checks.final_state_error, limits.final_state_error);
  EXPECT_LT(checks.max_abs_hamiltonian, limits.hamiltonian);
  EXPECT_LT(checks.max_minimum_condition_violation, limits.minimum_condition);
}

}  // namespace mintime::testing
