// The fixed-time start found by moving the target, and the continuation across folds in T, on a
// harmonic oscillator x'' = -4 x + u, |u| <= 1: its minimum times follow from the bang-bang
// structure in closed form (arcs of half a period between switches), computed here independently
// of the solver.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "indirect/continuation_support.hpp"
#include "indirect/fixed_time_homotopies.hpp"
#include "indirect/fixed_time_start.hpp"
#include "mintime/core/error.hpp"
#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/models/serial_chain_algorithms.hpp"
#include "support/double_integrator_dynamics.hpp"
#include "support/puma_problem.hpp"
#include "support/solution_expectations.hpp"

namespace mintime::indirect {
namespace {

constexpr double kFrequency = 2.0;  // [rad/s]

testing::DoubleIntegratorDynamics oscillator() {
  return testing::DoubleIntegratorDynamics(0.0, kFrequency * kFrequency);
}

ocp::TimeEnergyProblem to_rest_from(double x, double v) {
  return {Eigen::Vector2d(x, v),
          Eigen::Vector2d(0, 0),
          Eigen::VectorXd::Constant(1, -1.0),
          Eigen::VectorXd::Constant(1, 1.0),
          {}};
}

/// The state after t under the constant control u, from (x, v): a rotation about x = u / w^2.
Eigen::Vector2d arc(const Eigen::Vector2d& from, double u, double t) {
  const double w = kFrequency, centre = u / (w * w), a = from[0] - centre, b = from[1] / w;
  return {centre + a * std::cos(w * t) + b * std::sin(w * t),
          w * (-a * std::sin(w * t) + b * std::cos(w * t))};
}

/// The minimum time to rest from `start`: u = s for tau, then k arcs of pi / w with u switching
/// sign, then u = -+s for r, (tau, r) in [0, pi / w] solving "at rest at 0" by Newton from a grid
/// of guesses; the shortest over s = +-1 and k < 12.
double minimum_time_to_rest(const Eigen::Vector2d& start) {
  const double half = std::numbers::pi / kFrequency;
  double best = std::numeric_limits<double>::infinity();
  for (const double s : {1.0, -1.0}) {
    for (int k = 0; k < 12; ++k) {
      const auto end = [&](const Eigen::Vector2d& p) {
        Eigen::Vector2d z = arc(start, s, p[0]);
        double u = s;
        for (int i = 0; i <= k; ++i) {
          u = -u;
          z = arc(z, u, i < k ? half : p[1]);
        }
        return z;
      };
      for (double tau = 0.05; tau < half; tau += 0.1) {
        for (double r = 0.05; r < half; r += 0.1) {
          Eigen::Vector2d p(tau, r);
          for (int it = 0; it < 50; ++it) {
            const Eigen::Vector2d e = end(p);
            Eigen::Matrix2d J;
            for (int c = 0; c < 2; ++c) {
              Eigen::Vector2d q = p;
              q[c] += 1e-7;
              J.col(c) = (end(q) - e) / 1e-7;
            }
            p -= J.fullPivLu().solve(e);
          }
          if (end(p).norm() < 1e-10 && p.minCoeff() >= 0.0 && p.maxCoeff() <= half + 1e-12)
            best = std::min(best, p[0] + k * half + p[1]);
        }
      }
    }
  }
  return best;
}

bool logged(const IndirectSolution& s, const std::string& text) {
  return std::any_of(s.log.begin(), s.log.end(), [&](const ContinuationStep& step) {
    return step.accepted && step.message.find(text) != std::string::npos;
  });
}

// The arcs reproduce the textbook case: from (1, 0) two half periods, T = 2 pi / w (a degenerate
// end of the structure, tau = 0, which Newton approaches slowly: 1e-6), and from (1, 0.5) the
// value of a separate computation (scipy's fsolve on the same switching structure, and a
// bisection on the reachable set's radius).
TEST(FixedTimeStart, BangBangReferenceTimes) {
  EXPECT_NEAR(minimum_time_to_rest({1.0, 0.0}), std::numbers::pi, 1e-6);
  EXPECT_NEAR(minimum_time_to_rest({1.0, 0.5}), 3.4850887645, 1e-8);
}

// Minimum energy in 4 s (the minimum time is pi): the controls saturate on part of the move, and
// Newton from the straight line diverges. Moving the target from where the free swing ends
// reaches it. The problem is convex (linear dynamics, convex cost and box), so the extremal that
// passes the checks is the minimiser.
TEST(FixedTimeStart, MovingTargetReachesASaturatedMinimumEnergyMove) {
  auto dynamics = oscillator();
  const ocp::TimeEnergyProblem problem = to_rest_from(1.0, 0.0);
  ContinuationOptions options;
  options.collocation.tolerance = 1e-6;
  const IndirectSolution s = solve_minimum_energy(dynamics, problem, 4.0, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  ASSERT_FALSE(s.log.empty());
  EXPECT_FALSE(s.log.front().accepted) << s.log.front().message;  // the straight line
  EXPECT_TRUE(logged(s, "with the target moved 1 of the way")) << s.message;
  EXPECT_NE(s.message.find("from a moving target"), std::string::npos) << s.message;
  EXPECT_GT((s.controls.array().abs() > 1.0 - 1e-9).count(), 0);
  testing::expect_checks_pass(dynamics, problem, s);

  options.moving_target_start = false;
  const IndirectSolution without = solve_minimum_energy(dynamics, problem, 4.0, options);
  EXPECT_NE(without.status, Status::success);
  // Shorter than the minimum time (pi) no target is reached: the failure says how far it got.
  options.moving_target_start = true;
  const IndirectSolution too_short = solve_minimum_energy(dynamics, problem, 3.0, options);
  EXPECT_NE(too_short.status, Status::success);
  EXPECT_NE(too_short.message.find("moving the target stopped at"), std::string::npos)
      << too_short.message;
  options.max_steps = 0;
  EXPECT_THROW(solve_minimum_energy(dynamics, problem, 4.0, options), InvalidArgument);
}

// Stretching T alone, on the double integrator's unit move without bounds: from the guesses over
// T/2 = 1.5 s to T = 3 s, where the minimum-energy control is u = (6 / T^2)(1 - 2 t / T) and
// u = -lam_v (eps = W = 1).
TEST(FixedTimeStart, StretchingTLandsOnTheClosedFormMinimumEnergyMove) {
  testing::DoubleIntegratorDynamics dynamics(0.0, 0.0);
  ocp::TimeEnergyProblem problem = to_rest_from(0.0, 0.0);
  problem.final_state << 1.0, 0.0;
  problem.control_lower[0] = -100.0;
  problem.control_upper[0] = 100.0;
  ContinuationOptions options;
  bvp::CollocationOptions collocation;
  collocation.tolerance = 1e-8;
  std::vector<ContinuationStep> log;
  const double T = 3.0;
  const bvp::BvpSolution s = detail::fixed_time_by_stretching_time(
      dynamics, problem, options, 1.0, T, collocation, "minimum energy", log);
  ASSERT_EQ(s.status, Status::success) << s.message;
  ASSERT_GE(log.size(), 2u);
  EXPECT_NE(log.front().message.find("over T = 1.5 s"), std::string::npos) << log.front().message;
  EXPECT_NE(log.back().message.find("over T = 3 s, on the way from 1.5 s"), std::string::npos)
      << log.back().message;
  for (std::size_t i = 0; i < s.mesh.size(); ++i) {
    const double t = s.mesh[i] * T;  // the mesh is in s = t / T
    EXPECT_NEAR(-s.y(3, static_cast<Eigen::Index>(i)), 6.0 / (T * T) * (1.0 - 2.0 * t / T), 1e-6)
        << t;
  }
  // Where no other T converges from the guesses (far shorter than the bounds allow), it says so.
  problem.control_lower[0] = -1.0;
  problem.control_upper[0] = 1.0;
  const bvp::BvpSolution none = detail::fixed_time_by_stretching_time(
      dynamics, problem, options, 1.0, 0.01, collocation, "minimum energy", log);
  EXPECT_NE(none.status, Status::success);
  EXPECT_NE(none.message.find("T/8 ... 8T"), std::string::npos) << none.message;
  // Other T beyond the doubles are skipped, not passed on (2 T = inf would be invalid input).
  bvp::BvpSolution huge;
  EXPECT_NO_THROW(huge = detail::fixed_time_by_stretching_time(
                      dynamics, problem, options, 1.0, 1e308, collocation, "minimum energy", log));
  EXPECT_NE(huge.status, Status::success);
}

// Under gravity, holding still is no extremal of minimum energy (lam_dq = -M W g would have to be
// constant while lam_q' = -H_q grows). Over 1 s the PUMA's cheapest move of joint 1 by 0.5 deg
// swings the arm about, far from every guess: Newton diverges from the guessed paths and from a
// moving target. Over 0.5 s they converge, and T stretched from there reaches 1 s. The answer
// costs less than two admissible controls computed independently: holding the arm at q = 0, and
// the quintic joint path's inverse-dynamics torques.
TEST(FixedTimeStart, StretchingTReachesAMinimumEnergyMoveFarFromTheGuesses) {
  auto dynamics = testing::puma_torques();
  const ocp::TimeEnergyProblem problem = testing::puma_move_to(0.5, 0.0, 0.0);
  ContinuationOptions options = testing::puma_options(problem);
  options.collocation.tolerance = 1e-6;
  const double T = 1.0;
  const IndirectSolution s = solve_minimum_energy(dynamics, problem, T, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NE(s.message.find("through other final times"), std::string::npos) << s.message;
  EXPECT_TRUE(logged(s, "over T = 1 s, on the way from 0.5 s")) << s.message;
  testing::expect_checks_pass(dynamics, problem, s);
  const double energy = check_solution(dynamics, problem, s).cost.energy_term;

  const models::ArmDynamics arm = testing::puma_model();
  models::SerialChainData<double> data(arm.chain());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  const double holding = 0.5 * inverse_dynamics(arm.chain(), data, zero, zero, zero).squaredNorm();
  const models::GuessPath quintic =
      models::quintic_arm_path(arm, problem.initial_state, problem.final_state);
  constexpr int kIntervals = 2000;  // Simpson's rule
  double path_energy = 0.0;
  Eigen::VectorXd x, rate;
  for (int k = 0; k <= kIntervals; ++k) {
    const double sk = static_cast<double>(k) / kIntervals;
    quintic(sk, T, x, rate);
    const Eigen::VectorXd tau =
        inverse_dynamics(arm.chain(), data, Eigen::VectorXd(x.head(3)), Eigen::VectorXd(x.tail(3)),
                         Eigen::VectorXd(rate.tail(3)));
    ASSERT_TRUE((tau.array().abs() <= problem.control_upper.array()).all()) << tau.transpose();
    const double weight = k == 0 || k == kIntervals ? 1.0 : k % 2 == 1 ? 4.0 : 2.0;
    path_energy += weight * 0.5 * tau.squaredNorm() * T / (3.0 * kIntervals);
  }
  EXPECT_LT(energy, holding * T);
  EXPECT_LT(energy, path_energy);

  options.moving_target_start = false;  // the slower routes off: the guesses alone fail
  EXPECT_NE(solve_minimum_energy(dynamics, problem, T, options).status, Status::success);
}

// The PUMA held at rest at q = 0 over 1e4 s: rounding tips it off its unstable rest and it tumbles
// for hours of simulated time. The holding motion that would seed the moving target gives up
// after detail::kMotionSteps steps and says so, instead of integrating for minutes.
TEST(FixedTimeStart, AHoldingMotionThatTumblesIsCutShort) {
  auto dynamics = testing::puma_torques();
  const ocp::TimeEnergyProblem problem = testing::puma_move_to(10.0, 10.0, 10.0);
  ContinuationOptions options = testing::puma_options(problem);
  std::vector<ContinuationStep> log;
  const bvp::BvpSolution s = detail::fixed_time_by_moving_target(
      dynamics, problem, options, 1.0, 1e4, options.collocation, "minimum energy", log);
  EXPECT_NE(s.status, Status::success);
  EXPECT_NE(s.message.find("takes more than 100000 integration steps"), std::string::npos)
      << s.message;
}

// From (3, 1) the branch of time-energy extremals folds several times (T(eps) turns back where
// one more half period of saturation sets in): the eps continuation stalls at each fold and the
// branch is followed in T across it (without that it stalls at the first, T = 32 s). The end is
// the bang-bang minimum time, approached from above. The moving target is off: the folds alone.
TEST(FixedTimeStart, ContinuationCrossesFoldsInTToTheMinimumTime) {
  auto dynamics = oscillator();
  const ocp::TimeEnergyProblem problem = to_rest_from(3.0, 1.0);
  ContinuationOptions options;
  options.eps_start = 10.0;
  options.eps_end = 1e-3;
  options.collocation.tolerance = 1e-6;
  options.moving_target_start = false;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_TRUE(logged(s, "across a fold in T")) << s.message;
  // Every accepted step after a crossing: T falls as eps falls.
  const ContinuationStep* previous = nullptr;
  for (const ContinuationStep& step : s.log) {
    if (!step.accepted || step.fixed_time) continue;
    if (previous && step.eps < previous->eps) {
      EXPECT_LE(step.final_time, previous->final_time * (1 + 1e-4));
    }
    previous = &step;
  }
  const double minimum = minimum_time_to_rest({3.0, 1.0});
  EXPECT_GE(s.final_time, minimum - 1e-9);
  EXPECT_NEAR(s.final_time, minimum, 1e-5);
  testing::expect_checks_pass(dynamics, problem, s);
}

// A step to a tighter tolerance may grow its mesh step_mesh_growth times (plus the slack), one at
// the tolerance its start was solved at only the square root of that; never past max_nodes.
TEST(FixedTimeStart, StepMeshBudgetDependsOnTheToleranceChange) {
  ContinuationOptions options;
  options.step_mesh_growth = 9.0;
  options.step_mesh_slack = 50;
  bvp::CollocationOptions tighter, same;
  tighter.max_nodes = same.max_nodes = 5000;
  EXPECT_TRUE(detail::cap_step_mesh(options, 100, tighter, false));
  EXPECT_EQ(tighter.max_nodes, 950);
  EXPECT_TRUE(detail::cap_step_mesh(options, 100, same, true));
  EXPECT_EQ(same.max_nodes, 350);
  bvp::CollocationOptions small;
  small.max_nodes = 300;
  EXPECT_FALSE(detail::cap_step_mesh(options, 100, small, true));
  EXPECT_EQ(small.max_nodes, 300);
}

}  // namespace
}  // namespace mintime::indirect
