// The guess-free start on PUMA 600 moves whose first continuation fails: seconds each.

#include <gtest/gtest.h>

#include <algorithm>

#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "support/puma_problem.hpp"
#include "support/solution_expectations.hpp"

namespace mintime::indirect {
namespace {

using testing::puma_move_to;
using testing::puma_options;
using testing::puma_torques;

// (0, 0, 0) -> (-62, 5, 30) deg: no start scales above eps_end, and the closest below it
// (eps' = 8.9e-4 at 0.595 s) lies on a branch that folds back near eps = 8.9e-4, short of eps_end;
// its rise stalls even at the final tolerance. The guess path at the T where the straight line
// converged lands on other extremals; from the one at 0.621 s (eps' = 4.2e-4) the continuation
// rises to eps_end.
TEST(ContinuationStart, PumaFoldedRiseFallsBackToAnotherExtremal) {
  auto dynamics = puma_torques();
  const auto problem = puma_move_to(-62, 5, 30);
  const IndirectSolution s = solve_time_energy(dynamics, problem, puma_options(problem));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NEAR(s.final_time, 0.667756, 1e-6);
  const auto from_path = [](const ContinuationStep& step) {
    return step.message.starts_with("another fixed-time start from the guess path");
  };
  const auto fallback = std::find_if(s.log.begin(), s.log.end(), from_path);
  ASSERT_NE(fallback, s.log.end());
  // Before it, the rise from the closest start failed short of eps_end.
  double highest = 0.0;
  for (auto step = s.log.begin(); step != fallback; ++step)
    if (step->accepted && !step->fixed_time) highest = std::max(highest, step->eps);
  EXPECT_GT(highest, 8e-4);
  EXPECT_LT(highest, 9e-4);
  testing::expect_checks_pass(dynamics, problem, s);
}

}  // namespace
}  // namespace mintime::indirect
