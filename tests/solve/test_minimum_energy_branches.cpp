// Minimum-energy moves whose every direct route fails, reached by following a stalled homotopy's
// branch of fixed-time solutions in its arclength (bvp::continue_by_arclength). Each answer is
// checked against an admissible control computed independently: the torques that drive the
// quintic joint path, from the dynamics' own f(x, u) = a(x) + B(x) u (affine in u in the torque
// form), cost more.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <string>

#include "mintime/solve/problem_builder.hpp"
#include "mintime/solve/solve_problem.hpp"

namespace mintime::solve {
namespace {

constexpr const char* kThreeLinkArm = R"(angle_unit: deg
model:
  dh:
    links:
      - {a: 0.29, mass: 2.02, com: [-0.145, 0, 0], inertia: {xx: 0, yy: 0.01416, zz: 0.01416}, effort: 35.4}
      - {a: 0.74, mass: 4.56, com: [-0.370, 0, 0], inertia: {xx: 0, yy: 0.20809, zz: 0.20809}, effort: 56.2}
      - {a: 0.68, mass: 7.57, com: [-0.340, 0, 0], inertia: {xx: 0, yy: 0.2917, zz: 0.2917}, effort: 53.2}
  gravity: [0, 0, -9.81]
  state_form: torque
start: {q: [0, 0, 0]}
target: {q: [-64.8, -10.9, -50.7]}
cost: {type: energy, final_time: 2.18}
solver: {tolerance: 1e-6}
)";

/// (1/2) int |tau|^2 dt over the quintic rest-to-rest path from x0 to xf in T (Simpson's rule),
/// with tau solving f(x, tau) = (dq, ddq) exactly; false in `within` if a torque leaves the box.
double quintic_path_energy(ocp::DifferentiableDynamics& dynamics,
                           const ocp::TimeEnergyProblem& problem, double T, bool& within) {
  const int nx = dynamics.state_dim(), n = nx / 2, nu = dynamics.control_dim();
  const Eigen::VectorXd move = problem.final_state.head(n) - problem.initial_state.head(n);
  constexpr int kIntervals = 2000;
  Eigen::VectorXd x(nx), rate(nx), a, u = Eigen::VectorXd::Zero(nu);
  Eigen::MatrixXd fx, B;
  double energy = 0.0;
  within = true;
  for (int k = 0; k <= kIntervals; ++k) {
    const double s = static_cast<double>(k) / kIntervals;
    const double p = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    const double dp = 30.0 * s * s * (1.0 - s) * (1.0 - s) / T;
    const double ddp = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (T * T);
    x << problem.initial_state.head(n) + p * move, dp * move;
    rate << dp * move, ddp * move;
    dynamics.jacobians(x, Eigen::VectorXd::Zero(nu), a, fx, B);
    u = B.bottomRows(n).partialPivLu().solve((rate - a).tail(n));
    within = within && (u.array() >= problem.control_lower.array()).all() &&
             (u.array() <= problem.control_upper.array()).all();
    const double weight = k == 0 || k == kIntervals ? 1.0 : k % 2 == 1 ? 4.0 : 2.0;
    energy += weight * 0.5 * u.squaredNorm() * T / (3.0 * kIntervals);
  }
  return energy;
}

std::size_t accepted_steps_along(const SolveOutcome& out, const std::string& branch) {
  const auto& log = out.solution.log;
  return static_cast<std::size_t>(std::count_if(log.begin(), log.end(), [&](const auto& step) {
    return step.accepted && step.message.find("along " + branch) != std::string::npos;
  }));
}

void expect_cheaper_than_the_quintic_path(BuiltProblem& built, const SolveOutcome& out, double T) {
  bool within = false;
  const double quintic = quintic_path_energy(*built.dynamics, built.problem, T, within);
  ASSERT_TRUE(within);
  EXPECT_LT(out.checks.cost.energy_term, quintic);
}

// A planar three-link arm (no gravity torque: the joint axes are vertical) in 2.18 s. The guessed
// paths diverge, and moving the target from the start stalls at s = 0.156 of the way, where the
// branch of solutions turns nearly vertical in s (steps of 1/256 miss it); stretching T from other
// final times fails too. Followed in its arclength the moving target's branch goes on to s = 1.
TEST(MinimumEnergyBranches, ArclengthCarriesTheMovingTargetPastWhereItStalled) {
  BuiltProblem built = build_problem(io::parse_problem_string(kThreeLinkArm, "arm.yaml"));
  const SolveOutcome out = solve_problem(built);
  ASSERT_TRUE(out.success()) << out.message;
  EXPECT_GT(accepted_steps_along(out, "the moving target's branch from s = 0.15"), 5u);
  EXPECT_NE(out.message.find("from the moving target's branch from s = 0.15"), std::string::npos)
      << out.message;
  EXPECT_LT(out.checks.final_state_error, 1e-6);
  expect_cheaper_than_the_quintic_path(built, out, 2.18);
}

// PUMA 600 in 2.95 s, under gravity: guesses and moving target diverge, and the stretch in T
// from T/8 stalls near 1.80 s, where the branch of solutions turns steeply (steps of 1/256 in
// s miss it). Followed in its arclength the branch in T goes on to 2.95 s.
TEST(MinimumEnergyBranches, ArclengthCarriesTheStretchInTPastItsFold) {
  BuiltProblem built = build_problem(io::parse_problem_string(R"(
model: {preset: puma600_three_joints, state_form: torque}
start: {q: [0, 0, 0]}
target: {q: [10.21, 7.13, -50.35]}
cost: {type: energy, final_time: 2.95}
solver: {tolerance: 1e-6}
)",
                                                              "puma.yaml"));
  const SolveOutcome out = solve_problem(built);
  ASSERT_TRUE(out.success()) << out.message;
  EXPECT_GT(accepted_steps_along(out, "the branch in T from"), 5u);
  EXPECT_NE(out.message.find("from the branch in T from"), std::string::npos) << out.message;
  EXPECT_NE(out.message.find("solves, the parameter turning back"), std::string::npos)
      << out.message;
  // Each attempt along the branch is logged at its own T.
  const auto& log = out.solution.log;
  EXPECT_TRUE(std::any_of(log.begin(), log.end(), [](const auto& step) {
    return step.message.find("along the branch in T") != std::string::npos && step.final_time < 2.9;
  }));
  expect_cheaper_than_the_quintic_path(built, out, 2.95);
}

}  // namespace
}  // namespace mintime::solve
