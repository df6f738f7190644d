// Paper 001's arm (current form, +-12 V) through the energy-perturbation continuation: the solution
// must pass its own independent checks and T must fall monotonically as eps falls (label "slow").
#include <gtest/gtest.h>

#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "support/pedro_move.hpp"
#include "support/solution_expectations.hpp"

namespace mintime::indirect {
namespace {

/// The paper's continuation from eps = 10, with T = 2 s as the first guess.
ContinuationOptions from_eps_ten(double eps_end, double tolerance) {
  ContinuationOptions options;
  options.eps_end = eps_end;
  options.final_time_guess = 2.0;
  options.collocation.tolerance = tolerance;
  return options;
}

TEST(PedroArmIndirect, ContinuationSolutionsCheckThemselves) {
  auto dynamics = testing::pedro_dynamics();
  const ocp::TimeEnergyProblem problem = testing::pedro_move();
  const ContinuationOptions options = from_eps_ten(0.01, 1e-5);  // at 1e-4 |H| reaches 5e-6
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  double previous = 1e9;
  for (const auto& step : s.log) {
    if (!step.accepted || step.fixed_time) continue;
    EXPECT_LT(step.final_time, previous) << "eps " << step.eps;
    previous = step.final_time;
  }
  testing::expect_checks_pass(dynamics, problem, s, {.minimum_condition = 1e-9});
  // The controls saturate somewhere (eps is small enough to press against the 12 V bound).
  EXPECT_NEAR(s.controls.cwiseAbs().maxCoeff(), 12.0, 1e-9);
}

// Steps before eps_end are solved at intermediate_tolerance, the last at the requested one: the
// same optimum as with every step at the requested tolerance, on smaller meshes on the way.
TEST(PedroArmIndirect, IntermediateStepsAtTheLooserTolerance) {
  auto dynamics = testing::pedro_dynamics();
  const ocp::TimeEnergyProblem problem = testing::pedro_move();
  ContinuationOptions options = from_eps_ten(0.01, 1e-5);
  options.intermediate_tolerance = 0.0;
  const IndirectSolution tight = solve_time_energy(dynamics, problem, options);
  options.intermediate_tolerance = 1e-2;
  const IndirectSolution loose = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(tight.status, Status::success) << tight.message;
  ASSERT_EQ(loose.status, Status::success) << loose.message;
  EXPECT_NEAR(loose.final_time, tight.final_time, 1e-6 * tight.final_time);
  EXPECT_LE(loose.bvp.max_rms_residual, 1e-5);
  const auto nodes_on_the_way = [](const IndirectSolution& s, double tolerance) {
    long nodes = 0;
    for (std::size_t k = 0; k + 1 < s.log.size(); ++k) {
      if (s.log[k].accepted) {
        EXPECT_LE(s.log[k].max_rms_residual, tolerance) << s.log[k].eps;
      }
      nodes += s.log[k].nodes;
    }
    return nodes;
  };
  EXPECT_LT(2 * nodes_on_the_way(loose, 1e-2), nodes_on_the_way(tight, 1e-5));
}

// The tangent predictor's derivative in log eps equals central differences of two solves on the
// same mesh, at an eps where the voltages saturate on part of the move.
TEST(PedroArmIndirect, LogEpsDerivativeEqualsDifferencesOfSolves) {
  auto dynamics = testing::pedro_dynamics();
  const ocp::TimeEnergyProblem problem = testing::pedro_move();
  const IndirectSolution s = solve_time_energy(dynamics, problem, from_eps_ten(0.01, 1e-4));
  ASSERT_EQ(s.status, Status::success) << s.message;
  ASSERT_NEAR(s.controls.cwiseAbs().maxCoeff(), 12.0, 1e-9);  // saturated somewhere
  ASSERT_LT(s.controls.cwiseAbs().minCoeff(), 11.0);          // and free somewhere
  const auto [rhs, bc] = pmp_log_eps_derivative(dynamics, problem, s.eps);
  const bvp::SolutionDerivative d = bvp::solution_derivative(
      pmp_boundary_value_problem(dynamics, problem, s.eps), s.bvp, rhs, bc);
  ASSERT_EQ(d.status, Status::success);
  bvp::CollocationOptions one_pass;  // Newton converges tightly; the refinement is not taken
  one_pass.max_mesh_iterations = 1;
  one_pass.coarsen = false;
  one_pass.tolerance = 1e-10;
  const double delta = 1e-4;
  const auto at = [&](double log_step) {
    return bvp::solve_bvp(pmp_boundary_value_problem(dynamics, problem, s.eps * std::exp(log_step)),
                          s.bvp.mesh, s.bvp.y, s.bvp.p, one_pass);
  };
  const bvp::BvpSolution up = at(delta), down = at(-delta);
  ASSERT_EQ(up.mesh.size(), s.bvp.mesh.size());
  const double dT = (up.p[0] - down.p[0]) / (2.0 * delta);
  EXPECT_GT(std::abs(d.dp[0]), 1e-3);
  EXPECT_NEAR(d.dp[0], dT, 1e-3 * std::abs(dT));
  const Eigen::MatrixXd dy = (up.y - down.y) / (2.0 * delta);
  EXPECT_LT((d.dy - dy).cwiseAbs().maxCoeff(), 1e-3 * dy.cwiseAbs().maxCoeff());
}

// The paper's own third-order state (q, dq, ddq) and the current form (q, dq, i) describe the same
// motion, so their optima must agree: two models, two derivative paths (the recursions in a
// one-direction AD scalar for the jerk form, in double for the current form), one T*.
TEST(PedroArmIndirect, JerkAndCurrentFormsReachTheSameOptimum) {
  const auto solve = [](models::ArmStateForm form) {
    auto dynamics = testing::pedro_dynamics(form);
    const ocp::TimeEnergyProblem problem = testing::pedro_move();
    const IndirectSolution s = solve_time_energy(dynamics, problem, from_eps_ten(0.002, 1e-4));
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
