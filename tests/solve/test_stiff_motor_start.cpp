// A three-joint arm driven through gears by DC motors whose electrical time constant L/R is 1.5
// ms, in a move of about 2 s: on the initial 41 nodes Newton converges to a collocation solution
// of the unresolved fast mode far from the true one (Lobatto IIIa does not damp it), and every
// refined mesh diverges from there, at every T of the start's search. On a mesh fine enough for
// the fastest eigenvalue of f_x the start converges. Checked against the same arm with the
// inductance neglected (voltage_static): as L -> 0 the currents follow the voltages at once,
// so the minimum time with L is slightly longer, by about the time constant.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "mintime/solve/problem_builder.hpp"
#include "mintime/solve/solve_problem.hpp"

namespace mintime::solve {
namespace {

std::string arm_with_motors(const std::string& state_form) {
  return R"(model:
  dh:
    convention: standard
    links:
      - {a: 0, alpha: 90, d: 0.15, mass: 7.27, com: [-0.335, 0, 0], inertia: {xx: 0.001, yy: 0.27196, zz: 0.27196}}
      - {a: 0.33, mass: 3.94, com: [-0.165, 0, 0], inertia: {xx: 0.001, yy: 0.03576, zz: 0.03576}}
      - {a: 0.4, mass: 3.88, com: [-0.2, 0, 0], inertia: {xx: 0.001, yy: 0.05173, zz: 0.05173}}
  motors: {R: 2.91, L: 0.0044, Ke: 0.3, Kt: 0.25, N: 100, I_m: 0.0000731}
  state_form: )" +
         state_form + R"(
bounds: {lower: -13.14, upper: 13.14}
start: {q: [-12.8, 44.56, 23.03]}
target: {q: [42.0, -2.42, 59.82]}
cost: {eps_start: 10, eps_end: 0.002}
solver: {tolerance: 1e-6}
)";
}

SolveOutcome solve_text(const std::string& text) {
  BuiltProblem built = build_problem(io::parse_problem_string(text, "p.yaml"));
  return solve_problem(built);
}

TEST(StiffMotorStart, FixedTimeStartResolvesTheElectricalMode) {
  const SolveOutcome with_inductance = solve_text(arm_with_motors("voltage_current"));
  ASSERT_TRUE(with_inductance.success()) << with_inductance.message;
  const auto& log = with_inductance.solution.log;
  EXPECT_TRUE(std::any_of(log.begin(), log.end(), [](const indirect::ContinuationStep& step) {
    return step.accepted && step.message.find("nodes for its fastest mode") != std::string::npos;
  })) << with_inductance.message;

  const SolveOutcome without = solve_text(arm_with_motors("voltage_static"));
  ASSERT_TRUE(without.success()) << without.message;
  const double T = with_inductance.solution.final_time, T0 = without.solution.final_time;
  const double time_constant = 0.0044 / 2.91;
  EXPECT_GT(T, T0);
  EXPECT_LT(T - T0, time_constant) << T << " against " << T0;
}

}  // namespace
}  // namespace mintime::solve
