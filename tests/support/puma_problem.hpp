#pragma once

// The PUMA 600's first three joints in the torque form as the indirect solver's tests solve them:
// rest-to-rest moves under the preset's torque limits, with the settings `mintime solve` uses.

#include <Eigen/Core>
#include <numbers>

#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/arm_guess_path.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/ocp/dynamics_interface.hpp"

namespace mintime::testing {

inline models::ArmDynamics puma_model() {
  return models::ArmDynamics(models::puma600_three_joints(), {}, models::ArmStateForm::torque);
}

inline ocp::DynamicsAdapter<models::ArmDerivatives> puma_torques() {
  return ocp::DynamicsAdapter<models::ArmDerivatives>(models::ArmDerivatives(puma_model()));
}

/// From rest at q = 0 to rest at q = (q1, q2, q3) [deg] under |tau| <= (300, 400, 200) N m.
inline ocp::TimeEnergyProblem puma_move_to(double q1, double q2, double q3) {
  const double deg = std::numbers::pi / 180.0;
  Eigen::VectorXd target = Eigen::VectorXd::Zero(6);
  target.head(3) << q1 * deg, q2 * deg, q3 * deg;
  return {Eigen::VectorXd::Zero(6),
          target,
          Eigen::Vector3d(-300, -400, -200),
          Eigen::Vector3d(300, 400, 200),
          {}};
}

/// Those of `mintime solve` for a PUMA problem file with eps_start 0.1, eps_end 1e-3 and the 1 s
/// guess: the quintic joint path as the second guess.
inline indirect::ContinuationOptions puma_options(const ocp::TimeEnergyProblem& problem) {
  indirect::ContinuationOptions options;
  options.eps_start = 0.1;
  options.eps_end = 1e-3;
  options.final_time_guess = 1.0;
  options.guess_path =
      models::quintic_arm_path(puma_model(), problem.initial_state, problem.final_state);
  return options;
}

}  // namespace mintime::testing
