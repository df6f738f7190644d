// The guess-free start's search over T and the continuation's rule that T never rises as eps
// falls, on a double integrator against gravity (closed-form minimum time) and the PUMA 600.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "support/double_integrator_dynamics.hpp"
#include "support/puma_problem.hpp"
#include "support/solution_expectations.hpp"
#include "support/unit_move.hpp"

namespace mintime::indirect {
namespace {

// Holding still costs u = g: a long move costs more energy than a shorter one, and a fixed-time
// start with T too long cannot be scaled into a free-time solution.
constexpr double g = 0.5;

testing::DoubleIntegratorDynamics under_gravity() {
  return testing::DoubleIntegratorDynamics(g);
}

using testing::unit_move;  // rest to rest over a unit distance under |u| <= 1

/// Bang-bang minimum time of the unit move: accelerate at 1 - g, brake at 1 + g.
double minimum_time() {
  const double up = 1.0 - g, down = 1.0 + g;
  const double peak = std::sqrt(2.0 / (1.0 / up + 1.0 / down));
  return peak / up + peak / down;
}

ContinuationOptions options_from(double final_time_guess) {
  ContinuationOptions options;
  options.eps_start = 1.0;
  options.eps_end = 1e-4;
  options.final_time_guess = final_time_guess;
  return options;
}

/// T moves with eps from accepted step to accepted step (within share of T): it falls as eps
/// falls, and rises as eps rises.
void expect_time_follows_eps(const IndirectSolution& s, double share) {
  const ContinuationStep* previous = nullptr;
  for (const ContinuationStep& step : s.log) {
    if (!step.accepted || step.fixed_time) continue;
    if (previous) {
      EXPECT_GE((step.final_time - previous->final_time) * (step.eps > previous->eps ? 1 : -1),
                -share * previous->final_time)
          << "eps " << previous->eps << " -> " << step.eps;
    }
    previous = &step;
  }
}

/// A fixed-time start of the first search, from the straight line or the guess path (not one of
/// the second search, from a nearby solution or a moving target).
bool from_guessed_path(const ContinuationStep& step) {
  return step.fixed_time && (step.message.starts_with("fixed-time start: ") ||
                             step.message.starts_with("fixed-time start from the guess path"));
}

std::vector<double> fixed_time_attempts(const IndirectSolution& s) {
  std::vector<double> T;
  for (const ContinuationStep& step : s.log)
    if (step.fixed_time) T.push_back(step.final_time);
  return T;
}

// A guess far too short (no control within the bounds makes the move in 0.1 s) and one far too
// long (h0 >= 0) both end at the closed-form minimum time, approached from above.
TEST(ContinuationStart, TooShortAndTooLongGuessesReachTheMinimumTime) {
  auto dynamics = under_gravity();
  for (const double guess : {0.1, 40.0}) {
    SCOPED_TRACE(guess);
    const IndirectSolution s = solve_time_energy(dynamics, unit_move(), options_from(guess));
    ASSERT_EQ(s.status, Status::success) << s.message;
    EXPECT_NEAR(s.final_time, minimum_time(), 3e-3);
    EXPECT_GE(s.final_time, minimum_time());
    expect_time_follows_eps(s, 1e-9);
    const std::vector<double> tried = fixed_time_attempts(s);
    ASSERT_GE(tried.size(), 2u);
    if (guess < 1.0)
      EXPECT_EQ(tried[1], 2.0 * guess);  // the first one failed: doubled
    else
      EXPECT_EQ(tried[1], 0.5 * guess);  // converged but too long: halved
    const SolutionChecks checks = check_solution(dynamics, unit_move(), s);
    EXPECT_LT(checks.final_state_error, 1e-6);
    EXPECT_LT(checks.max_abs_hamiltonian, 1e-6);
  }
}

// No T has a solution when the control can only push (u in [0.5, 1]: no rest at the target): the
// search tries distinct T only, ends, and says what it tried; out-of-range settings are errors.
TEST(ContinuationStart, SearchWithoutAnySolutionEnds) {
  auto dynamics = testing::DoubleIntegratorDynamics();
  auto problem = unit_move();
  problem.control_lower[0] = 0.5;
  ContinuationOptions options = options_from(1.0);
  options.final_time_search = 100;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  EXPECT_NE(s.status, Status::success);
  EXPECT_NE(s.message.find("no fixed-time start converged"), std::string::npos) << s.message;
  std::vector<double> tried;
  for (const ContinuationStep& step : s.log)
    if (from_guessed_path(step) && (tried.empty() || step.final_time != tried.back()))
      tried.push_back(step.final_time);  // each T once (a T may be tried from two guesses)
  EXPECT_LE(tried.size(), 101u);
  // The second search, by moving the target, ran too and failed the same way.
  EXPECT_NE(s.message.find("from fixed-time starts found by moving the target: no fixed-time "
                           "start converged"),
            std::string::npos)
      << s.message;
  for (std::size_t a = 0; a < tried.size(); ++a) {
    EXPECT_TRUE(std::isnormal(tried[a])) << tried[a];
    for (std::size_t b = 0; b < a; ++b)
      EXPECT_GE(std::max(tried[a], tried[b]), 1.01 * std::min(tried[a], tried[b]))
          << tried[a] << " repeats " << tried[b];
  }
  options.final_time_search = -1;
  EXPECT_THROW(solve_time_energy(dynamics, problem, options), InvalidArgument);
  options.final_time_search = 101;
  EXPECT_THROW(solve_time_energy(dynamics, problem, options), InvalidArgument);
}

// Without the search the too-short guess has no start at all, and the failure says what was tried.
TEST(ContinuationStart, WithoutTheSearchATooShortGuessFailsClearly) {
  auto dynamics = under_gravity();
  ContinuationOptions options = options_from(0.1);
  options.final_time_search = 0;
  const IndirectSolution s = solve_time_energy(dynamics, unit_move(), options);
  ASSERT_NE(s.status, Status::success);
  EXPECT_NE(s.message.find("no fixed-time start converged, for T = 0.1 s"), std::string::npos)
      << s.message;
}

// With bounds that never bind, J = T + (eps/2) int u^2 with u = g + w, int w = 0 (rest to rest) and
// int w^2 = 12 / T^3 at best: T* = (18 eps / (1 + eps g^2 / 2))^(1/4). A fixed-time start at
// 0.5 s scales to eps' = 0.0035, below eps_end = 0.1: with no further T to try, the continuation
// rises from there, T rising with eps, and ends on the closed form.
TEST(ContinuationStart, RisesToEpsEndFromAStartBelowIt) {
  auto dynamics = under_gravity();
  auto problem = unit_move();
  problem.control_lower[0] = -100.0;
  problem.control_upper[0] = 100.0;
  ContinuationOptions options = options_from(0.5);
  options.eps_end = 0.1;
  options.final_time_search = 0;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  const auto optimum = [](double eps) {
    return std::pow(18.0 * eps / (1.0 + eps * g * g / 2.0), 0.25);
  };
  EXPECT_NEAR(s.final_time, optimum(0.1), 1e-6);
  ASSERT_GE(s.log.size(), 3u);
  EXPECT_NEAR(s.log[1].eps, 0.5 * 0.5 * 0.5 * 0.5 / (18.0 - 0.0625 * g * g / 2.0), 1e-6);
  double previous_eps = 0.0, previous_T = 0.0;
  for (const ContinuationStep& step : s.log) {
    if (!step.accepted || step.fixed_time) continue;
    EXPECT_GT(step.eps, previous_eps);
    EXPECT_GE(step.final_time, previous_T * (1.0 - 1e-9));
    EXPECT_NEAR(step.final_time, optimum(step.eps), 1e-2 * step.final_time) << step.eps;
    previous_eps = step.eps;
    previous_T = step.final_time;
  }
}

using testing::puma_model;
using testing::puma_move_to;
using testing::puma_options;
using testing::puma_torques;

ocp::TimeEnergyProblem puma_move() {
  return puma_move_to(30, -40, 60);
}

/// The distinct T of the search's fixed-time starts, in the order tried (a T may be tried from
/// two guesses).
std::vector<double> searched_fixed_times(const IndirectSolution& s) {
  std::vector<double> T;
  for (const ContinuationStep& step : s.log)
    if (from_guessed_path(step) && (T.empty() || step.final_time != T.back()))
      T.push_back(step.final_time);
  return T;
}

// A move of 1000 under |u| <= 1 takes 2 sqrt(1000) = 63.2 s, beyond the walk's 32 s from the 1 s
// guess, where every T fails: the search goes further out (x64 reaches it) instead of giving up.
TEST(ContinuationStart, ALongMoveBeyondTheWalkIsFoundFurtherOut) {
  auto dynamics = testing::DoubleIntegratorDynamics();
  auto problem = unit_move();
  problem.final_state[0] = 1000.0;
  ContinuationOptions options = options_from(1.0);
  options.eps_end = 1e-4;
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  const double T = 2.0 * std::sqrt(1000.0);
  EXPECT_GT(s.final_time, T);
  EXPECT_LT(s.final_time - T, 1e-8 * T);
  const std::vector<double> tried = searched_fixed_times(s);
  ASSERT_EQ(tried.size(), 12u);  // the guess, the walk's 10, then x64
  EXPECT_EQ(tried.back(), 64.0);
}

// (0, 0, 0) -> (-62, 5, 30) deg: the start at the 1 s guess is too long to scale, the walk's 0.5 s
// too short (eps' = 3.3e-4), and the bisection point 0.71 s between them fails from both guesses.
// The search goes on around that failure: between the too-short bound and it, then between it and
// the too-long bound, in turn, every T tried once.
TEST(ContinuationStart, PumaSearchBisectsAroundAFailureBetweenTheBounds) {
  auto dynamics = puma_torques();
  const auto problem = puma_move_to(-62, 5, 30);
  ContinuationOptions options = puma_options(problem);
  options.final_time_search = 4;
  options.max_steps = 1;  // the search is what is tested
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  const std::vector<double> tried = searched_fixed_times(s);
  ASSERT_EQ(tried.size(), 5u);
  const double failure = std::sqrt(0.5);
  EXPECT_EQ(tried[0], 1.0);
  EXPECT_EQ(tried[1], 0.5);
  EXPECT_DOUBLE_EQ(tried[2], failure);
  EXPECT_DOUBLE_EQ(tried[3], std::sqrt(0.5 * failure));
  EXPECT_DOUBLE_EQ(tried[4], std::sqrt(failure * 1.0));
  for (std::size_t a = 0; a < tried.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      EXPECT_GE(std::max(tried[a], tried[b]), 1.01 * std::min(tried[a], tried[b]))
          << tried[a] << " repeats " << tried[b];
}

// (0, 0, 0) -> (-64, 56, -27) deg: the search ends at 0.755 s (eps' = 8.6e-4, below eps_end), and
// T(eps) is steep on the way up (0.755 s to 0.901 s by eps_end). On the coarse meshes of the
// intermediate tolerance the rise stalls at eps = 9.2e-4; that solution re-solved at the final
// tolerance carries a finer mesh, from which the next step reaches eps_end.
TEST(ContinuationStart, PumaSteepRiseReachesEpsEndFromAFinerMesh) {
  auto dynamics = puma_torques();
  const auto problem = puma_move_to(-64, 56, -27);
  const IndirectSolution s = solve_time_energy(dynamics, problem, puma_options(problem));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NEAR(s.final_time, 0.900614, 1e-6);
  const auto polish = std::find_if(s.log.begin(), s.log.end(), [](const ContinuationStep& step) {
    return step.message.starts_with("at the final tolerance");
  });
  ASSERT_NE(polish, s.log.end());
  EXPECT_TRUE(polish->accepted);
  EXPECT_LT(polish->eps, 1e-3);
  expect_time_follows_eps(s, 1e-4);
  testing::expect_checks_pass(
      dynamics, problem, s,
      {.final_state_error = 1e-5});  // the open-loop integration amplifies the residual
}

// The PUMA 600 under gravity with a 1 s guess: the fixed-time start at 1 s is too long to scale
// (h0 >= 0). Solved from there without the search, the free-time problem lands on an extremal
// along which T rises as eps falls, which no branch of minimisers does; the continuation then
// refuses those steps, stalls at once, and follows the branch in T instead (across_fold) to a
// branch of minimisers, which reaches eps_end. With the search (the default) it starts at 0.5 s
// and reaches eps_end on another one, shorter still.
TEST(ContinuationStart, PumaFromATooLongGuess) {
  auto dynamics = puma_torques();
  ContinuationOptions options;
  options.eps_start = 0.1;
  options.eps_end = 1e-3;
  options.final_time_guess = 1.0;
  options.balanced_weights_start = false;  // the logs below follow one continuation

  options.final_time_search = 0;
  options.max_time_rise = -1.0;  // no test: T rises along the path
  options.max_steps = 4;
  const IndirectSolution rising = solve_time_energy(dynamics, puma_move(), options);
  double largest_rise = 0.0, previous = INFINITY;
  for (const ContinuationStep& step : rising.log) {
    if (!step.accepted || step.fixed_time) continue;
    largest_rise = std::max(largest_rise, step.final_time / previous - 1.0);
    previous = step.final_time;
  }
  EXPECT_GT(largest_rise, 1e-3);

  options.max_time_rise = 1e-4;
  options.max_steps = 200;
  const IndirectSolution refused = solve_time_energy(dynamics, puma_move(), options);
  ASSERT_EQ(refused.status, Status::success) << refused.message;
  const auto logged = [&](const std::string& text) {
    return std::any_of(refused.log.begin(), refused.log.end(), [&](const ContinuationStep& step) {
      return step.message.find(text) != std::string::npos;
    });
  };
  EXPECT_TRUE(logged("rejected: T rose"));
  EXPECT_TRUE(logged("across a fold in T"));
  expect_time_follows_eps(refused, 1e-7);
  testing::expect_checks_pass(dynamics, puma_move(), refused);

  options.final_time_search = ContinuationOptions{}.final_time_search;
  const IndirectSolution s = solve_time_energy(dynamics, puma_move(), options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_LT(s.final_time, 0.6);
  EXPECT_LT(s.final_time, refused.final_time);
  expect_time_follows_eps(s, 1e-7);
  testing::expect_checks_pass(dynamics, puma_move(), s);
}

// A large move of the PUMA 600 under gravity, (0, 0, 0) -> (86, 76, 45) deg: from the 1 s guess
// neither guess converges at 1 s or 2 s; the search finds starts near 0.55 s, too short for the
// scaling above eps_end, and the continuation rises to eps_end from the closest; the solution
// passes its independent checks.
TEST(ContinuationStart, PumaLargeMoveFoundByTheSearch) {
  auto dynamics = puma_torques();
  auto problem = puma_move();
  const double deg = std::numbers::pi / 180.0;
  problem.final_state.head(3) << 86 * deg, 76 * deg, 45 * deg;
  ContinuationOptions options;
  options.eps_start = 0.1;
  options.eps_end = 1e-3;
  options.final_time_guess = 1.0;
  options.guess_path =
      models::quintic_arm_path(puma_model(), problem.initial_state, problem.final_state);
  const IndirectSolution s = solve_time_energy(dynamics, problem, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_GT(fixed_time_attempts(s).size(), 2u);
  expect_time_follows_eps(s, 1e-7);
  testing::expect_checks_pass(dynamics, problem, s);
}

}  // namespace
}  // namespace mintime::indirect
