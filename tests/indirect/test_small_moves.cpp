// Small moves, solved in states scaled to their sizes where the problem as posed fails
// (ContinuationOptions::scale_small_moves):
// checked against closed forms and by the independent checks in the original states, with the
// final-state error measured against the move itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/ocp/scaled_states.hpp"
#include "support/double_integrator_dynamics.hpp"
#include "support/pedro_move.hpp"
#include "support/unit_move.hpp"

namespace mintime::indirect {
namespace {

ocp::TimeEnergyProblem move_by(double d) {
  ocp::TimeEnergyProblem problem = testing::unit_move();
  problem.final_state[0] = d;
  return problem;
}

// x1'' = u, |u| <= 1 over d: the time-energy optimum at eps = 1e-4 lies 1.67e-9 above the
// bang-bang 2 sqrt(d) at every d (the problem is scale invariant in units of sqrt(d)), down to
// moves where every state is far below the collocation's absolute floor.
TEST(SmallMoves, DoubleIntegratorAtEveryScale) {
  testing::DoubleIntegratorDynamics dynamics;
  ContinuationOptions options = testing::from_eps_one(1e-4);
  for (const double d : {1e-3, 1e-4, 1e-6, 1e-8}) {
    SCOPED_TRACE(d);
    const ocp::TimeEnergyProblem problem = move_by(d);
    const IndirectSolution s = solve_time_energy(dynamics, problem, options);
    ASSERT_EQ(s.status, Status::success) << s.message;
    // From 1e-6 down the problem as posed fails; the scaled states solve it.
    if (d <= 1e-6) {
      EXPECT_NE(s.message.find("as the problem as posed failed"), std::string::npos) << s.message;
    }
    const double T = 2.0 * std::sqrt(d);
    EXPECT_GT(s.final_time, T);
    EXPECT_LT(s.final_time - T, 1e-8 * T);
    // In the original states: it ends at d, at rest, and its integrated control does too.
    EXPECT_NEAR(s.states(0, s.states.cols() - 1), d, 1e-12 * d);
    // (The forward integration runs at an absolute tolerance of 1e-12: a few of those per step
    // are what it can tell at d = 1e-8.)
    const SolutionChecks checks = check_solution(dynamics, problem, s);
    EXPECT_LT(checks.final_state_error, 1e-2 * d);
    EXPECT_LT(checks.max_abs_hamiltonian, 1e-6);
    EXPECT_LT(checks.max_minimum_condition_violation, 1e-9);
  }
}

// Minimum energy in a given T over a small distance, unconstrained: u = (6 d / T^2)(1 - 2 t / T),
// with costates lam2 = -u (eps = 1, W = 1).
TEST(SmallMoves, MinimumEnergyClosedForm) {
  testing::DoubleIntegratorDynamics dynamics;
  const double d = 1e-5, T = 0.01;  // the largest control 0.6, inside the bounds
  const IndirectSolution s = solve_minimum_energy(dynamics, move_by(d), T);
  ASSERT_EQ(s.status, Status::success) << s.message;
  for (Eigen::Index i = 0; i < s.controls.cols(); ++i) {
    const double t = s.time[static_cast<std::size_t>(i)];
    const double u = 6.0 * d / (T * T) * (1.0 - 2.0 * t / T);
    EXPECT_NEAR(s.controls(0, i), u, 1e-6 * 0.6) << "t = " << t;
    EXPECT_NEAR(s.costates(1, i), -u, 1e-6 * 0.6) << "t = " << t;
    EXPECT_NEAR(s.states(0, i), d * (3.0 * t * t / (T * T) - 2.0 * t * t * t / (T * T * T)),
                1e-6 * d)
        << "t = " << t;
  }
}

// Paper 001's arm moved by 1e-6 deg on both joints (bang-bang voltages for under a millisecond):
// every independent check holds in the original states, and T is the one found in states scaled
// by hand to other sizes (velocities 1e-4 rad/s, currents 0.1 A) with the automatic scaling off.
TEST(SmallMoves, PedroArmByAMillionthOfADegree) {
  auto dynamics = testing::pedro_dynamics();
  ocp::TimeEnergyProblem problem = testing::pedro_move();
  const double move = 1e-6 * std::numbers::pi / 180.0;
  problem.final_state.head(2).setConstant(move);
  ContinuationOptions options;
  options.collocation.tolerance = 1e-5;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_GT(s.final_time, 0.0);
  EXPECT_LT(s.final_time, 0.002);
  const SolutionChecks checks = check_solution(dynamics, problem, s);
  EXPECT_LT(checks.final_state_error, 1e-6);
  EXPECT_LT(checks.max_abs_hamiltonian, 1e-6);
  EXPECT_LT(checks.max_minimum_condition_violation, 1e-9);

  Eigen::VectorXd scale(6);
  scale << move, move, 1e-4, 1e-4, 0.1, 0.1;
  ocp::ScaledStates by_hand(dynamics, problem.initial_state, scale);
  ocp::TimeEnergyProblem scaled = problem;
  scaled.initial_state = by_hand.scaled_state(problem.initial_state);
  scaled.final_state = by_hand.scaled_state(problem.final_state);
  ContinuationOptions as_posed = options;
  as_posed.scale_small_moves = false;
  const IndirectSolution other = solve_time_energy(by_hand, scaled, as_posed);
  ASSERT_EQ(other.status, Status::success) << other.message;
  EXPECT_NEAR(other.final_time, s.final_time, 1e-8 * s.final_time);
}

}  // namespace
}  // namespace mintime::indirect
