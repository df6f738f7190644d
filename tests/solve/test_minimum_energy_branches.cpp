// Minimum-energy moves that take the slower routes: a stalled homotopy's branch of fixed-time
// solutions followed in its arclength (bvp::continue_by_arclength), and extremals that are no
// minimum. Each answer is compared with an admissible control computed independently: the
// torques that drive the quintic joint path, from the dynamics' own f(x, u) = a(x) + B(x) u
// (affine in u in the torque form).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <sstream>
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

/// A rest-to-rest move from 0 in T [s] of a two-link arm in a vertical plane, each link a rod
/// "{a, mass, I, effort}" (DH, torque form).
std::string vertical_two_link(const std::array<std::array<double, 4>, 2>& links,
                              const std::string& target, double T) {
  std::ostringstream text;
  text << "angle_unit: deg\nmodel:\n  dh:\n    links:\n";
  for (const auto& [a, mass, inertia, effort] : links)
    text << "      - {a: " << a << ", mass: " << mass << ", com: [" << -a / 2 << ", 0, 0], "
         << "inertia: {xx: 0, yy: " << inertia << ", zz: " << inertia << "}, effort: " << effort
         << "}\n";
  text << "  gravity: [0, -9.81, 0]\n  state_form: torque\nstart: {q: [0, 0]}\ntarget: {q: "
       << target << "}\ncost: {type: energy, final_time: " << T << "}\nsolver: {tolerance: 1e-6}\n";
  return text.str();
}

/// The summary's guessed-path energy is the quintic path's, computed apart.
void expect_reference_is_the_quintic(BuiltProblem& built, const SolveOutcome& out, double T) {
  ASSERT_TRUE(out.reference_path_energy.has_value());
  bool within = false;
  EXPECT_NEAR(*out.reference_path_energy,
              quintic_path_energy(*built.dynamics, built.problem, T, within), 1e-6);
  EXPECT_TRUE(within);
}

bool warned_not_the_minimum(const SolveOutcome& out) {
  return std::any_of(out.warnings.begin(), out.warnings.end(), [](const std::string& w) {
    return w.find("an extremal but not the minimum") != std::string::npos;
  });
}

// A two-link arm in a vertical plane (|tau| <= 144.8, 14.8 N m) in 1.55 s. The guesses fail, and
// the moving target reaches an extremal (converged at the final tolerance) that costs J = 1867,
// more than the 1405 of the control that drives the quintic joint path, computed apart: it is no
// minimum. The search goes on, and the stretch in T reaches a cheaper extremal, below the
// quintic's.
TEST(MinimumEnergyBranches, AnExtremalDearerThanTheGuessedPathIsNotKept) {
  BuiltProblem built = build_problem(io::parse_problem_string(
      vertical_two_link({{{0.57, 4.33, 0.11723, 144.8}, {0.3, 5.33, 0.03997, 14.8}}},
                        "[57.0, 34.1]", 1.55),
      "arm.yaml"));
  const SolveOutcome out = solve_problem(built);
  ASSERT_TRUE(out.success()) << out.message;
  expect_reference_is_the_quintic(built, out, 1.55);
  EXPECT_LT(out.checks.cost.energy_term, *out.reference_path_energy);
  const auto& log = out.solution.log;
  EXPECT_TRUE(std::any_of(log.begin(), log.end(), [](const auto& step) {
    return step.accepted &&
           step.message.find("with the target moved 1 of the way") != std::string::npos;
  })) << "the moving target's dearer extremal";
  EXPECT_NE(out.message.find("through other final times, as the extremal found before cost more"),
            std::string::npos)
      << out.message;
  EXPECT_FALSE(warned_not_the_minimum(out));
}

// A move the guesses solve below the guessed path's energy takes no slower route: the example's
// two-link arm in a horizontal plane, 1.5 s.
TEST(MinimumEnergyBranches, AnAnswerCheaperThanTheGuessedPathEndsTheSearch) {
  BuiltProblem built = build_problem(io::parse_problem_file(
      std::string(MINTIME_SOURCE_DIR) + "/examples/problems/two_link_minimum_energy.yaml"));
  const SolveOutcome out = solve_problem(built);
  ASSERT_TRUE(out.success()) << out.message;
  expect_reference_is_the_quintic(built, out, 1.5);
  EXPECT_LT(out.checks.cost.energy_term, *out.reference_path_energy);
  const auto& log = out.solution.log;
  EXPECT_TRUE(std::none_of(log.begin(), log.end(), [](const auto& step) {
    return step.message.find("with the target moved") != std::string::npos ||
           step.message.find("over T =") != std::string::npos;
  }));
  EXPECT_FALSE(warned_not_the_minimum(out));
}

// Where no route finds an extremal cheaper than the guessed path's control, the solution passes
// its checks and a warning says it is not the minimum: a two-link arm in a vertical plane in
// 1.07 s, J = 866 against 563 for the quintic joint path.
TEST(MinimumEnergyBranches, ADearerExtremalThatStaysIsWarnedAbout) {
  BuiltProblem built = build_problem(io::parse_problem_string(
      vertical_two_link({{{0.33, 4.34, 0.03939, 90.2}, {0.28, 6.34, 0.04142, 32.8}}},
                        "[69.6, -39.2]", 1.07),
      "arm.yaml"));
  const SolveOutcome out = solve_problem(built);
  ASSERT_TRUE(out.success()) << out.message;
  expect_reference_is_the_quintic(built, out, 1.07);
  EXPECT_GT(out.checks.cost.energy_term, *out.reference_path_energy);
  EXPECT_TRUE(warned_not_the_minimum(out));
  EXPECT_NE(out.message.find("no route found an extremal cheaper than the guessed path's control"),
            std::string::npos)
      << out.message;
}

}  // namespace
}  // namespace mintime::solve
