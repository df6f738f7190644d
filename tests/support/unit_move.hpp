#pragma once

// The double integrator's unit move (x1' = x2, x2' = u, |u| <= 1 from rest at 0 to rest at 1) and
// the continuation the indirect solver's tests run on it.

#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::testing {

inline ocp::TimeEnergyProblem unit_move() {
  return {Eigen::Vector2d(0, 0),
          Eigen::Vector2d(1, 0),
          Eigen::VectorXd::Constant(1, -1.0),
          Eigen::VectorXd::Constant(1, 1.0),
          {}};
}

/// The continuation from eps = 1 with T = 3 s as the first guess.
inline indirect::ContinuationOptions from_eps_one(double eps_end) {
  indirect::ContinuationOptions options;
  options.eps_start = 1.0;
  options.eps_end = eps_end;
  options.final_time_guess = 3.0;
  return options;
}

}  // namespace mintime::testing
