#pragma once

// Paper 001's move for tests and benchmarks: the two-link DC-motor arm (documented default
// options, rotor inertia in M), rest to rest from (0, 0) to (45, 60) deg under +-bound volts.

#include <numbers>

#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::testing {

inline ocp::DynamicsAdapter<models::ArmDerivatives> pedro_dynamics(
    models::ArmStateForm form = models::ArmStateForm::voltage_current) {
  const auto arm = models::pedro_two_link_arm();
  return ocp::DynamicsAdapter<models::ArmDerivatives>(
      models::ArmDerivatives(models::ArmDynamics(arm.chain, arm.motors, form, true)));
}

inline ocp::TimeEnergyProblem pedro_move(double bound = 12.0) {
  const double deg = std::numbers::pi / 180.0;
  Eigen::VectorXd target = Eigen::VectorXd::Zero(6);
  target.head(2) << 45 * deg, 60 * deg;
  return {Eigen::VectorXd::Zero(6),
          target,
          Eigen::VectorXd::Constant(2, -bound),
          Eigen::VectorXd::Constant(2, bound),
          {}};
}

}  // namespace mintime::testing
