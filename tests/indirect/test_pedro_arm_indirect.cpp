// Paper 001's arm (current form, +-12 V) through the energy-perturbation continuation: the solution
// must pass its own independent checks and T must fall monotonically as eps falls (label "slow").
#include <gtest/gtest.h>

#include <numbers>

#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/presets.hpp"

namespace mintime::indirect {
namespace {

TEST(PedroArmIndirect, ContinuationSolutionsCheckThemselves) {
  const auto arm = models::pedro_two_link_arm();
  ocp::DynamicsAdapter<models::ArmDerivatives> dynamics(models::ArmDerivatives(
      models::ArmDynamics(arm.chain, arm.motors, models::ArmStateForm::voltage_current, true)));
  const double deg = std::numbers::pi / 180.0;
  Eigen::VectorXd target = Eigen::VectorXd::Zero(6);
  target.head(2) << 45 * deg, 60 * deg;
  const ocp::TimeEnergyProblem problem{Eigen::VectorXd::Zero(6),
                                       target,
                                       arm.motors[0].voltage_min * Eigen::VectorXd::Ones(2),
                                       arm.motors[0].voltage_max * Eigen::VectorXd::Ones(2),
                                       {}};
  ContinuationOptions options;
  options.eps_end = 0.01;
  options.final_time_guess = 2.0;
  options.collocation.tolerance = 1e-4;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  double previous = 1e9;
  for (const auto& step : s.log) {
    if (!step.accepted || step.message.rfind("fixed-time", 0) == 0) continue;
    EXPECT_LT(step.final_time, previous) << "eps " << step.eps;
    previous = step.final_time;
  }
  const SolutionChecks checks = check_solution(dynamics, problem, s);
  EXPECT_LT(checks.final_state_error, 1e-6);
  EXPECT_LT(checks.max_abs_hamiltonian, 1e-6);
  EXPECT_LT(checks.max_minimum_condition_violation, 1e-9);
  // The controls saturate somewhere (eps is small enough to press against the 12 V bound).
  EXPECT_NEAR(s.controls.cwiseAbs().maxCoeff(), 12.0, 1e-9);
}

// The paper's own third-order state (q, dq, ddq) and the current form (q, dq, i) describe the same
// motion, so their optima must agree: two models, two derivative engines (nested AD for the jerk
// form, the tangent recursion for the current form), one T*.
TEST(PedroArmIndirect, JerkAndCurrentFormsReachTheSameOptimum) {
  const auto arm = models::pedro_two_link_arm();
  const double deg = std::numbers::pi / 180.0;
  const auto solve = [&](models::ArmStateForm form) {
    ocp::DynamicsAdapter<models::ArmDerivatives> dynamics(
        models::ArmDerivatives(models::ArmDynamics(arm.chain, arm.motors, form, true)));
    Eigen::VectorXd target = Eigen::VectorXd::Zero(6);
    target.head(2) << 45 * deg, 60 * deg;
    const ocp::TimeEnergyProblem problem{Eigen::VectorXd::Zero(6), target,
                                         Eigen::VectorXd::Constant(2, -12.0),
                                         Eigen::VectorXd::Constant(2, 12.0),
                                         {}};
    ContinuationOptions options;
    options.eps_end = 0.002;
    options.final_time_guess = 2.0;
    options.collocation.tolerance = 1e-4;
    const IndirectSolution s = solve_time_energy(dynamics, problem, options);
    EXPECT_EQ(s.status, Status::success) << s.message;
    EXPECT_LT(check_solution(dynamics, problem, s).final_state_error, 1e-6);
    return s.final_time;
  };
  const double current = solve(models::ArmStateForm::voltage_current);
  const double jerk = solve(models::ArmStateForm::voltage_jerk);
  EXPECT_NEAR(jerk, current, 1e-5 * current);
}

}  // namespace
}  // namespace mintime::indirect
