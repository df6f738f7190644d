#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "indirect/homotopy_steps.hpp"
#include "mintime/core/error.hpp"
#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "support/double_integrator_dynamics.hpp"
#include "support/solution_expectations.hpp"
#include "support/unit_move.hpp"

namespace mintime::indirect {
namespace {

using DoubleIntegrator = testing::DoubleIntegratorDynamics;

using testing::from_eps_one;
using testing::unit_move;

/// The unit move with bounds that never become active.
ocp::TimeEnergyProblem unbounded_unit_move() {
  auto problem = unit_move();
  problem.control_lower[0] = -100.0;
  problem.control_upper[0] = 100.0;
  return problem;
}

// As eps -> 0 the time-energy optimum tends to the bang-bang minimum time 2 sqrt(d / a) = 2 s,
// from above and monotonically; the control approaches +-1 with one switch at T/2.
TEST(TimeEnergySolver, DoubleIntegratorApproachesTheMinimumTime) {
  DoubleIntegrator dynamics;
  ContinuationOptions options = from_eps_one(1e-4);
  const IndirectSolution s = solve_time_energy(dynamics, unit_move(), options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NEAR(s.final_time, 2.0, 2e-3);
  EXPECT_GE(s.final_time, 2.0);
  double previous = 1e9;
  for (const auto& step : s.log) {
    if (!step.accepted) continue;
    EXPECT_LT(step.final_time, previous + 1e-12) << "eps " << step.eps;
    previous = step.final_time;
  }
  // Bang-bang shape: saturated at the start and the end, switching near T/2.
  EXPECT_NEAR(s.controls(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(s.controls(0, s.controls.cols() - 1), -1.0, 1e-6);
  // H = 0 along the whole solution (autonomous problem, free final time).
  const ocp::RunningCost cost(unit_move(), 1, s.eps);
  for (Eigen::Index i = 0; i < s.states.cols(); ++i) {
    const Eigen::Vector2d f(s.states(1, i), s.controls(0, i));
    EXPECT_NEAR(ocp::hamiltonian(cost, s.controls.col(i), s.costates.col(i), f), 0.0, 1e-6);
  }
}

// Each step of the log carries the work and time of its BVP: the last accepted one the final
// solution's Newton iterations and factorisations, every one a positive time, and all together
// no more than the whole solve took.
TEST(TimeEnergySolver, LogRecordsEachStepsWorkAndTime) {
  DoubleIntegrator dynamics;
  const auto start = std::chrono::steady_clock::now();
  const IndirectSolution s = solve_time_energy(dynamics, unit_move(), from_eps_one(1e-3));
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(s.status, Status::success) << s.message;
  ASSERT_FALSE(s.log.empty());
  const ContinuationStep& last = s.log.back();
  ASSERT_TRUE(last.accepted);
  EXPECT_EQ(last.newton_iterations, s.bvp.newton_iterations);
  EXPECT_EQ(last.factorisations, s.bvp.jacobian_evaluations);
  EXPECT_EQ(last.seconds, s.bvp.seconds);
  double sum = 0.0;
  int factorisations = 0;
  for (const ContinuationStep& step : s.log) {
    EXPECT_GT(step.seconds, 0.0) << step.message;
    EXPECT_GE(step.newton_iterations, 0) << step.message;
    EXPECT_GE(step.factorisations, 0) << step.message;
    EXPECT_LE(step.factorisations, step.newton_iterations + 1) << step.message;
    sum += step.seconds;
    factorisations += step.factorisations;
  }
  EXPECT_LE(sum, elapsed);
  EXPECT_GT(factorisations, 0);  // at least the fixed-time start factorises
}

// The secant guess through two constant solutions on different meshes: linear in s (the weight and
// H(T) homotopies) and in log eps (the eps continuation's secant predictor, eps falling), with
// the later solution itself where the line leaves T > 0, the two s coincide, or the earlier one
// has no rates for its cubic.
TEST(SecantGuess, ExtrapolatesLinearlyOrKeepsTheLatestSolution) {
  bvp::BvpSolution before, now;
  before.mesh = {0.0, 1.0};
  before.y = Eigen::MatrixXd::Ones(2, 2);
  before.yp = Eigen::MatrixXd::Zero(2, 2);
  before.p = Eigen::VectorXd::Constant(1, 1.0);
  now.mesh = {0.0, 0.5, 1.0};
  now.y = Eigen::MatrixXd::Constant(2, 3, 2.0);
  now.yp = Eigen::MatrixXd::Zero(2, 3);
  now.p = Eigen::VectorXd::Constant(1, 2.0);
  const bvp::BvpSolution ahead = detail::secant_guess(0.0, before, 1.0, now, 3.0);
  EXPECT_EQ(ahead.mesh, now.mesh);
  EXPECT_TRUE(ahead.y.isApproxToConstant(4.0));
  EXPECT_DOUBLE_EQ(ahead.p[0], 4.0);
  const bvp::BvpSolution falling =
      detail::secant_guess(std::log(1.0), before, std::log(0.5), now, std::log(0.25));
  EXPECT_TRUE(falling.y.isApproxToConstant(3.0));
  EXPECT_DOUBLE_EQ(falling.p[0], 3.0);
  EXPECT_EQ(detail::secant_guess(0.0, before, 1.0, now, -2.0).p[0], 2.0);  // T would be -1
  EXPECT_EQ(detail::secant_guess(1.0, before, 1.0, now, 3.0).p[0], 2.0);
  before.yp.resize(2, 0);
  EXPECT_EQ(detail::secant_guess(0.0, before, 1.0, now, 3.0).p[0], 2.0);
}

// Every solution checks itself: the computed control, integrated forward, reaches the target;
// H = 0 along the solution; the controls satisfy the minimum condition against the costates.
TEST(TimeEnergySolver, SolutionsPassTheirChecks) {
  DoubleIntegrator dynamics;
  const auto problem = unit_move();
  const IndirectSolution s = solve_time_energy(dynamics, problem, from_eps_one(1e-2));
  ASSERT_EQ(s.status, Status::success) << s.message;
  testing::expect_checks_pass(dynamics, problem, s, {.minimum_condition = 1e-12});
}

// The BVP's switching functions (the unclamped minimiser of H minus each bound) change sign exactly
// where u* = argmin H reaches or leaves a bound.
TEST(TimeEnergySolver, SwitchingFunctionsMarkTheSaturations) {
  DoubleIntegrator dynamics;
  const auto problem = unit_move();
  const IndirectSolution s = solve_time_energy(dynamics, problem, from_eps_one(1e-2));
  ASSERT_EQ(s.status, Status::success) << s.message;
  const bvp::BvpProblem P = pmp_boundary_value_problem(dynamics, problem, s.eps);
  ASSERT_EQ(P.switching_dim, 2);
  Eigen::VectorXd g(2);
  int saturated = 0;
  for (Eigen::Index i = 0; i < s.controls.cols(); ++i) {
    P.switching(s.bvp.mesh[i], s.bvp.y.col(i), s.bvp.p, g);
    const double u = s.controls(0, i);
    EXPECT_EQ(g[0] <= 0.0, u <= -1.0) << "node " << i;  // at the lower bound
    EXPECT_EQ(g[1] >= 0.0, u >= 1.0) << "node " << i;   // at the upper bound
    saturated += std::abs(u) >= 1.0;
  }
  EXPECT_GT(saturated, 0);
  EXPECT_LT(saturated, s.controls.cols());
}

// Trapezoidal time share on a hand-made solution: saturated on [0, 0.5], half of [0.5, 1].
TEST(TimeEnergySolver, SaturatedTimeShareIsTrapezoidalInTime) {
  IndirectSolution s;
  s.bvp.mesh = {0.0, 0.5, 1.0};
  s.controls = Eigen::RowVector3d(1.0, -0.996, 0.2);  // within 0.5 % of the range, then inside
  EXPECT_DOUBLE_EQ(saturated_time_share(unit_move(), s), 0.75);
  EXPECT_DOUBLE_EQ(saturated_time_share(unit_move(), s, 1e-3), 0.25);
  s.controls.resize(1, 2);
  EXPECT_THROW(saturated_time_share(unit_move(), s), InvalidArgument);
}

// The eps = 1 problem has a closed form when the bounds are not active: u linear in t, and H = 0
// gives T; check T against the unconstrained solution of min T + 1/2 int u^2 for a unit move.
TEST(TimeEnergySolver, UnconstrainedEnergyTimeClosedForm) {
  DoubleIntegrator dynamics;
  const auto problem = unbounded_unit_move();
  ContinuationOptions options;
  options.eps_start = options.eps_end = 1.0;
  options.final_time_guess = 2.0;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  // Rest-to-rest minimum energy for fixed T costs 12 d^2 / T^3; J(T) = T + 6 / T^3 is stationary at
  // T^4 = 18.
  const double T = std::pow(18.0, 0.25);
  EXPECT_NEAR(s.final_time, T, 1e-6);
  // There the energy term 6 / T^3 is T / 3 and J = 4 T / 3.
  const CostIntegrals cost = check_solution(dynamics, problem, s).cost;
  EXPECT_NEAR(cost.energy, 12.0 / (T * T * T), 1e-6);
  EXPECT_NEAR(cost.time_term, T, 1e-6);
  EXPECT_EQ(cost.fuel, 0.0);
  EXPECT_NEAR(cost.objective, 4.0 * T / 3.0, 1e-6);
}

// Continuing an earlier solution reaches the same optimum as one continuation all the way.
TEST(TimeEnergySolver, ContinuingFromASolutionEqualsOneContinuation) {
  DoubleIntegrator dynamics;
  ContinuationOptions options = from_eps_one(1e-3);
  const IndirectSolution whole = solve_time_energy(dynamics, unit_move(), options);
  ASSERT_EQ(whole.status, Status::success) << whole.message;
  options.eps_end = 0.1;
  const IndirectSolution first = solve_time_energy(dynamics, unit_move(), options);
  ASSERT_EQ(first.status, Status::success) << first.message;
  options.eps_end = 1e-3;
  const IndirectSolution rest = continue_time_energy(dynamics, unit_move(), first, options);
  ASSERT_EQ(rest.status, Status::success) << rest.message;
  EXPECT_EQ(rest.eps, 1e-3);
  EXPECT_GT(rest.log.size(), first.log.size());
  EXPECT_NEAR(rest.final_time, whole.final_time, 1e-7);
}

// A warm start from the solution for another bound: the bang-bang limit is T = 2 sqrt(d / U), so
// with eps small T scales close to 1 / sqrt(U); the warm-started solve must equal a fresh one.
TEST(TimeEnergySolver, WarmStartForAnotherBoundEqualsAFreshSolve) {
  DoubleIntegrator dynamics;
  ContinuationOptions options = from_eps_one(1e-3);
  const IndirectSolution base = solve_time_energy(dynamics, unit_move(), options);
  ASSERT_EQ(base.status, Status::success) << base.message;
  auto stronger = unit_move();
  stronger.control_lower[0] = -1.2;
  stronger.control_upper[0] = 1.2;
  const IndirectSolution warm = solve_from_guess(dynamics, stronger, 1e-3, base.bvp);
  ASSERT_EQ(warm.status, Status::success) << warm.message;
  const IndirectSolution fresh = solve_time_energy(dynamics, stronger, options);
  ASSERT_EQ(fresh.status, Status::success) << fresh.message;
  EXPECT_NEAR(warm.final_time, fresh.final_time, 1e-7);
  EXPECT_NEAR(warm.final_time, 2.0 / std::sqrt(1.2), 3e-3);
  EXPECT_EQ(warm.controls.cols(), static_cast<Eigen::Index>(warm.time.size()));
  EXPECT_LT(check_solution(dynamics, stronger, warm).final_state_error, 1e-6);
  bvp::BvpSolution not_free_time = base.bvp;
  not_free_time.p.resize(0);
  EXPECT_THROW(solve_from_guess(dynamics, stronger, 1e-3, not_free_time), InvalidArgument);
}

// The scaled start: the fixed-time solution at T = 1.5 s is an exact free-time solution at the
// eps whose optimum is 1.5 s; for the unconstrained unit move T^4 = 18 eps, so eps = 1.5^4 / 18.
TEST(TimeEnergySolver, ScaledStartLandsOnTheClosedForm) {
  DoubleIntegrator dynamics;
  const auto problem = unbounded_unit_move();
  ContinuationOptions options;
  options.eps_start = 1.0;
  options.eps_end = 0.1;
  options.final_time_guess = 1.5;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  ASSERT_GE(s.log.size(), 2u);
  EXPECT_NEAR(s.log[1].eps, std::pow(1.5, 4) / 18.0, 1e-6);
  EXPECT_NEAR(s.log[1].final_time, 1.5, 1e-6);
  EXPECT_NEAR(s.final_time, std::pow(18.0 * 0.1, 0.25), 1e-6);
  options.scaled_start = false;  // the literal path from eps_start gives the same end point
  const IndirectSolution literal = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(literal.status, Status::success) << literal.message;
  EXPECT_EQ(literal.log[1].eps, 1.0);
  EXPECT_NEAR(literal.final_time, s.final_time, 1e-7);
}

TEST(TimeEnergySolver, TargetEqualToStartAndBadInput) {
  DoubleIntegrator dynamics;
  auto same = unit_move();
  same.final_state = same.initial_state;
  const IndirectSolution s = solve_time_energy(dynamics, same);
  EXPECT_EQ(s.status, Status::success);
  EXPECT_EQ(s.final_time, 0.0);
  auto bad = unit_move();
  bad.control_lower[0] = 2.0;  // min >= max
  EXPECT_THROW(solve_time_energy(dynamics, bad), InvalidArgument);
  auto nan = unit_move();
  nan.final_state[0] = std::nan("");
  EXPECT_THROW(solve_time_energy(dynamics, nan), InvalidArgument);
  ContinuationOptions wrong;
  wrong.eps_end = 20.0;  // above eps_start
  EXPECT_THROW(solve_time_energy(dynamics, unit_move(), wrong), InvalidArgument);
}

// Free end components: to x1 = 1 with the final velocity free (lam2(T) = 0), or from x1 = 0 with
// the initial velocity free (lam2(0) = 0; the time reverse of the first). Without active bounds
// the best control is u = 3 (T - t) / T^3 (or its mirror), int u^2 = 3 / T^3, so
// T* = (4.5 eps)^(1/4) for J = T + (eps/2) int u^2.
TEST(TimeEnergySolver, FreeEndComponentsClosedForm) {
  DoubleIntegrator dynamics;
  for (const bool free_start : {false, true}) {
    SCOPED_TRACE(free_start);
    auto problem = unbounded_unit_move();
    if (free_start) {
      problem.initial_free = {false, true};
      problem.initial_state[1] = 0.7;  // a guess only
    } else {
      problem.final_free = {false, true};
      problem.final_state[1] = 0.7;
    }
    ContinuationOptions options = from_eps_one(0.1);
    const IndirectSolution s = solve_time_energy(dynamics, problem, options);
    ASSERT_EQ(s.status, Status::success) << s.message;
    EXPECT_NEAR(s.final_time, std::pow(4.5 * 0.1, 0.25), 1e-6);
    const Eigen::Index last = s.states.cols() - 1;
    const double T = s.final_time;
    if (free_start) {
      EXPECT_NEAR(s.costates(1, 0), 0.0, 1e-9);
      EXPECT_NEAR(s.states(1, 0), 3.0 / (2.0 * T), 1e-5);  // int_0^T 3 t / T^3 dt
      EXPECT_NEAR(s.states(1, last), 0.0, 1e-9);
    } else {
      EXPECT_NEAR(s.costates(1, last), 0.0, 1e-9);
      EXPECT_NEAR(s.states(1, last), 3.0 / (2.0 * T), 1e-5);
    }
    const SolutionChecks checks = check_solution(dynamics, problem, s);
    EXPECT_LT(checks.final_state_error, 1e-6);
    EXPECT_LT(checks.max_abs_hamiltonian, 1e-6);
  }
}

// Bounded, with the final velocity free, minimum time is full thrust all the way: T -> sqrt(2).
TEST(TimeEnergySolver, FreeFinalVelocityApproachesFullThrust) {
  DoubleIntegrator dynamics;
  auto problem = unit_move();
  problem.final_free = {false, true};
  const IndirectSolution s = solve_time_energy(dynamics, problem, from_eps_one(1e-4));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NEAR(s.final_time, std::sqrt(2.0), 2e-3);
  EXPECT_GE(s.final_time, std::sqrt(2.0));
  // Full thrust at half time (the node nearest T/2: the mesh crowds the kink near T).
  std::size_t half = 0;
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (std::abs(s.time[i] - s.final_time / 2) < std::abs(s.time[half] - s.final_time / 2))
      half = i;
  EXPECT_NEAR(s.controls(0, static_cast<Eigen::Index>(half)), 1.0, 1e-9);
}

// A move of 1e-4 from a guess of 3 s, 150 times too long (T* = 2 sqrt(1e-4) = 0.02 s). Scaled,
// it is the unit move at the same eps, so its control is as bang-bang: where it switches, u is free
// over 1e-3 of T, less than the 1 % of an interval within which the mesh takes the two kinks
// (u at each bound) as one. A node at either kink left every collocation point saturated and the
// Newton matrix singular at the final tolerance; one at their mean, where u is free, solves it.
TEST(TimeEnergySolver, AShortMoveFromAFarGuessSolves) {
  DoubleIntegrator dynamics;
  auto problem = unit_move();
  problem.final_state[0] = 1e-4;
  ContinuationOptions options;
  options.eps_start = 1.0;
  options.eps_end = 1e-3;
  options.final_time_guess = 3.0;
  options.collocation.tolerance = 1e-6;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  // The unit move's T at this eps is 2.0000003 s: the same ratio here.
  EXPECT_NEAR(s.final_time, 0.02, 1e-8);
  EXPECT_GE(s.final_time, 0.02);
}

// A component free at either end can take the other end's value: T = 0 when the rest agree.
TEST(TimeEnergySolver, FreeComponentsMakeATrivialTransfer) {
  DoubleIntegrator dynamics;
  auto problem = unit_move();
  problem.initial_free = {true, false};
  const IndirectSolution s = solve_time_energy(dynamics, problem);
  EXPECT_EQ(s.status, Status::success);
  EXPECT_EQ(s.final_time, 0.0);
  problem.initial_free = {true};  // one flag for two states
  EXPECT_THROW(solve_time_energy(dynamics, problem), InvalidArgument);
}

// Minimum energy in a fixed T: the unit move's u = (6 / T^2)(1 - 2 t / T), int u^2 / 2 = 6 / T^3.
TEST(TimeEnergySolver, MinimumEnergyInAFixedTimeClosedForm) {
  DoubleIntegrator dynamics;
  const double T = 3.0;
  const IndirectSolution s = solve_minimum_energy(dynamics, unbounded_unit_move(), T);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_TRUE(s.fixed_time);
  EXPECT_EQ(s.final_time, T);
  double energy = 0.0;
  for (Eigen::Index i = 0; i < s.controls.cols(); ++i) {
    const double t = s.time[i];
    EXPECT_NEAR(s.controls(0, i), 6.0 / (T * T) * (1.0 - 2.0 * t / T), 1e-6) << t;
    if (i > 0) {  // u is linear in t: int over the interval of u^2 / 2, exactly
      const double a = s.controls(0, i - 1), b = s.controls(0, i);
      energy += (s.time[i] - s.time[i - 1]) * (a * a + a * b + b * b) / 6.0;
    }
  }
  EXPECT_NEAR(energy, 6.0 / (T * T * T), 1e-9);
  const SolutionChecks checks = check_solution(dynamics, unbounded_unit_move(), s);
  EXPECT_LT(checks.final_state_error, 1e-6);
  EXPECT_LT(checks.max_abs_hamiltonian, 1e-6);  // H constant (not zero) along it
  EXPECT_NEAR(checks.cost.energy, 12.0 / (T * T * T), 1e-9);
  EXPECT_EQ(checks.cost.time_term, 0.0);  // T is given: J = (eps / 2) int u'Wu dt, eps = 1
  EXPECT_NEAR(checks.cost.objective, 0.5 * s.eps * 12.0 / (T * T * T), 1e-9);
  EXPECT_LT(checks.piecewise_final_state_error, 1e-6);

  // The piecewise integration restarts from the solution's own states: a solution whose states
  // are off the dynamics in the middle shows a gap at the end of each part started there.
  IndirectSolution corrupted = s;
  for (std::size_t i = 0; i < s.bvp.mesh.size(); ++i)
    if (s.bvp.mesh[i] > 0.4 && s.bvp.mesh[i] < 0.6) corrupted.bvp.y(0, i) += 1e-3;
  const SolutionChecks broken = check_solution(dynamics, unbounded_unit_move(), corrupted);
  EXPECT_GT(broken.piecewise_final_state_error, 1e-4);
  EXPECT_LT(broken.final_state_error, 1e-6);  // from the start it never reads those states
}

// With |u| <= 1 the unit move needs T >= 2 s: at 2.2 s the energy optimum saturates at both ends
// and checks itself; at 1.5 s there is no solution and the status says so.
TEST(TimeEnergySolver, MinimumEnergyWithBoundsAndATooShortTime) {
  DoubleIntegrator dynamics;
  const IndirectSolution s = solve_minimum_energy(dynamics, unit_move(), 2.2);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NEAR(s.controls(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(s.controls(0, s.controls.cols() - 1), -1.0, 1e-9);
  testing::expect_checks_pass(dynamics, unit_move(), s, {.minimum_condition = 1e-12});
  EXPECT_NE(solve_minimum_energy(dynamics, unit_move(), 1.5).status, Status::success);
  EXPECT_THROW(solve_minimum_energy(dynamics, unit_move(), 0.0), InvalidArgument);
  auto with_fuel = unit_move();
  with_fuel.fuel_weights = Eigen::VectorXd::Ones(1);  // not what solve_minimum_energy minimises
  EXPECT_THROW(solve_minimum_energy(dynamics, with_fuel, 2.2), InvalidArgument);
}

// Paper 002's weighted time-fuel cost c T + int |u| on the unit move under |u| <= 1, smoothed by
// (eps/2) u^2 with eps -> 0: bang-off-bang, full thrust for t1 = sqrt(c / (c + 2)), a coast, full
// braking for t1; J = c (t1 + 1/t1) + 2 t1 is least there, T* = t1 + 1/t1 (2.3094 s for c = 1).
// The fixed-time start solves the problem without the fuel term first.
ocp::TimeEnergyProblem unit_move_with_fuel() {
  auto problem = unit_move();
  problem.time_weight = 1.0;
  problem.fuel_weights = Eigen::VectorXd::Ones(1);
  return problem;
}

ContinuationOptions time_fuel_options() {
  // eps W |u| well above F at the start, or the dead zone |sigma| <= F swallows the whole
  // minimum-energy guess.
  ContinuationOptions options = from_eps_one(1e-4);
  options.eps_start = 100.0;
  return options;
}

TEST(TimeEnergySolver, TimeFuelIsBangOffBang) {
  DoubleIntegrator dynamics;
  auto problem = unit_move_with_fuel();
  const IndirectSolution s = solve_time_energy(dynamics, problem, time_fuel_options());
  ASSERT_EQ(s.status, Status::success) << s.message;
  const double t1 = std::sqrt(1.0 / 3.0);
  EXPECT_NEAR(s.final_time, t1 + 1.0 / t1, 5e-3);
  EXPECT_NEAR(s.controls(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(s.controls(0, s.controls.cols() - 1), -1.0, 1e-9);
  double fuel = 0.0;  // int |u| dt, 2 t1 in the limit
  for (Eigen::Index i = 0; i < s.controls.cols(); ++i) {
    const double t = s.time[i];
    if (std::abs(t - 0.5 * s.final_time) < 0.4) {
      EXPECT_EQ(s.controls(0, i), 0.0) << t;  // coast
    }
    if (i > 0)
      fuel +=
          0.5 * (t - s.time[i - 1]) * (std::abs(s.controls(0, i)) + std::abs(s.controls(0, i - 1)));
  }
  EXPECT_NEAR(fuel, 2.0 * t1, 5e-3);
  testing::expect_checks_pass(dynamics, problem, s, {.minimum_condition = 1e-9});
  // J = T + int |u| dt (+ the smoothing's small energy term): t1 + 1 / t1 + 2 t1 in the limit.
  const CostIntegrals cost = check_solution(dynamics, problem, s).cost;
  EXPECT_NEAR(cost.fuel, 2.0 * t1, 5e-3);
  EXPECT_NEAR(cost.objective, 3.0 * t1 + 1.0 / t1, 1e-2);
  EXPECT_GT(cost.energy_term, 0.0);
  EXPECT_LT(cost.energy_term, 1e-2);
  EXPECT_NEAR(cost.objective, cost.time_term + cost.energy_term + cost.fuel, 1e-12);
  problem.fuel_weights[0] = -1.0;
  EXPECT_THROW(solve_time_energy(dynamics, problem), InvalidArgument);
}

// From eps_start = 1 the dead zone |sigma| <= F = 1 swallows the start's controls and every
// route with the fuel term fails; without it the continuation reaches eps_end = 0.01, and the
// fuel raised from 0 to 1 there lands on the extremal that the continuation from eps_start = 100
// reaches, near the bang-off-bang limit. (At eps_end = 1e-3 the raise fails at once: the
// smoothing's transitions, 2 eps wide in sigma, fall between the nodes and the dead zone and the
// bounds leave Newton's matrix singular.)
TEST(TimeEnergySolver, FuelRaisedAtEpsEndWhereTheStartsFail) {
  DoubleIntegrator dynamics;
  const auto problem = unit_move_with_fuel();
  const IndirectSolution s = solve_time_energy(dynamics, problem, from_eps_one(1e-2));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NE(s.message.find("the fuel term raised from 0"), std::string::npos) << s.message;
  const double t1 = std::sqrt(1.0 / 3.0);
  EXPECT_NEAR(s.final_time, t1 + 1.0 / t1, 5e-3);
  EXPECT_NEAR(check_solution(dynamics, problem, s).cost.fuel, 2.0 * t1, 5e-3);
  testing::expect_checks_pass(dynamics, problem, s, {.minimum_condition = 1e-9});
  ContinuationOptions from_above = time_fuel_options();
  from_above.eps_end = 1e-2;
  const IndirectSolution direct = solve_time_energy(dynamics, problem, from_above);
  ASSERT_EQ(direct.status, Status::success) << direct.message;
  EXPECT_EQ(direct.message.find("the fuel term raised"), std::string::npos) << direct.message;
  EXPECT_NEAR(s.final_time, direct.final_time, 1e-6);
}

// A fuel term's fixed-time start cannot be scaled into a free-time solution. From a long first T
// (30 s) the free-time BVP started at that start lands on T <= 0; the free-time BVPs with
// H(T) = (1 - s) H0 lead from the start (s = 0) to it, and the continuation on to T* = 2.3094 s.
TEST(TimeEnergySolver, UnscaledStartReachesFreeTimeThroughTheHamiltonian) {
  DoubleIntegrator dynamics;
  const auto problem = unit_move_with_fuel();
  ContinuationOptions options = time_fuel_options();
  options.final_time_guess = 30.0;
  options.hamiltonian_homotopy = false;
  options.moving_target_start = false;  // it finds another start
  const IndirectSolution direct = solve_time_energy(dynamics, problem, options);
  EXPECT_NE(direct.status, Status::success);
  options.hamiltonian_homotopy = true;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  const double t1 = std::sqrt(1.0 / 3.0);
  EXPECT_NEAR(s.final_time, t1 + 1.0 / t1, 5e-3);
  EXPECT_LE(s.bvp.max_rms_residual, options.collocation.tolerance);
  int homotopy_steps = 0;
  for (const ContinuationStep& step : s.log)
    if (step.accepted && step.message.rfind("H(T) = ", 0) == 0) ++homotopy_steps;
  EXPECT_GE(homotopy_steps, 2);
  testing::expect_checks_pass(dynamics, problem, s, {.minimum_condition = 1e-9});

  // eps_end = eps_start: the homotopy's last step is the answer, at the final tolerance.
  options.eps_end = options.eps_start;
  const IndirectSolution at_start = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(at_start.status, Status::success) << at_start.message;
  EXPECT_LE(at_start.bvp.max_rms_residual, options.collocation.tolerance);
  EXPECT_EQ(at_start.eps, options.eps_start);
  testing::expect_checks_pass(dynamics, problem, at_start);
}

// A step's mesh may grow to step_mesh_growth times the mesh it starts from plus step_mesh_slack:
// with no growth allowed the saturating steps of the unit move, which need new nodes, fail and
// say why; with the default budget the same continuation reaches eps_end.
TEST(TimeEnergySolver, AStepsMeshStaysWithinItsBudget) {
  DoubleIntegrator dynamics;
  ContinuationOptions options = from_eps_one(1e-3);
  options.balanced_weights_start = false;
  ASSERT_EQ(solve_time_energy(dynamics, unit_move(), options).status, Status::success);
  options.step_mesh_growth = 1.0;
  options.step_mesh_slack = 0;
  const IndirectSolution s = solve_time_energy(dynamics, unit_move(), options);
  EXPECT_NE(s.status, Status::success);
  const bool named = std::any_of(s.log.begin(), s.log.end(), [](const ContinuationStep& step) {
    return step.message.find("the step's budget: 1 times its starting mesh") != std::string::npos;
  });
  EXPECT_TRUE(named) << s.message;
  options.step_mesh_growth = 0.5;
  EXPECT_THROW(solve_time_energy(dynamics, unit_move(), options), InvalidArgument);
}

}  // namespace
}  // namespace mintime::indirect
