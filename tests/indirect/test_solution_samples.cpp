#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mintime/core/error.hpp"
#include "mintime/indirect/solution_samples.hpp"
#include "support/double_integrator_dynamics.hpp"
#include "support/unit_move.hpp"

namespace mintime::indirect {
namespace {

using testing::from_eps_one;
using testing::unit_move;

TEST(SolutionSamples, CountCoversZeroToTheFinalTime) {
  EXPECT_EQ(sample_count(1.0, 0.25), 5u);  // 0, 0.25, ..., 1
  EXPECT_EQ(sample_count(1.0, 0.3), 5u);   // 0, 0.3, 0.6, 0.9 and 1
  EXPECT_EQ(sample_count(0.9, 0.3), 4u);   // 0.9 / 0.3 rounds below 3: still 0.9 itself
  EXPECT_EQ(sample_count(0.0, 0.1), 1u);
  EXPECT_EQ(sample_count(0.05, 0.1), 2u);  // 0 and T
  EXPECT_EQ(sample_count(2.0, 1e10), 2u);  // however long the period
  EXPECT_EQ(sample_count(2.0, 1e300), 2u);
  // More than anyone can take: saturated, for the caller's limit to refuse.
  EXPECT_EQ(sample_count(1.0, 1e-300), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(sample_count(1.0, 4.9e-324), std::numeric_limits<std::size_t>::max());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double period : {0.0, -0.1, nan, inf})
    EXPECT_THROW(sample_count(1.0, period), InvalidArgument) << period;
  EXPECT_THROW(sample_count(nan, 0.1), InvalidArgument);
}

// The unit move: near eps = 0 the optimum is
// bang-bang, u = +1 then -1 switching at T/2 = 1 s, x1 = t^2 / 2 before the switch and
// 1 - (T - t)^2 / 2 after it. The samples must show that motion at every instant, the switch
// included, where the mesh's nodes cluster but the samples do not.
TEST(SolutionSamples, BangBangDoubleIntegratorAtEverySample) {
  testing::DoubleIntegratorDynamics dynamics;
  const ocp::TimeEnergyProblem problem = unit_move();
  const IndirectSolution s = solve_time_energy(dynamics, problem, from_eps_one(1e-5));
  ASSERT_EQ(s.status, Status::success) << s.message;
  const double T = s.final_time, period = 0.001;
  const SolutionSamples samples = sample_solution(dynamics, problem, s, period);
  ASSERT_EQ(samples.time.size(), sample_count(T, period));
  EXPECT_EQ(samples.time.front(), 0.0);
  EXPECT_EQ(samples.time.back(), T);
  double worst_state = 0.0;
  int wrong_controls = 0;
  for (std::size_t k = 0; k < samples.time.size(); ++k) {
    const double t = samples.time[k];
    if (k + 1 < samples.time.size()) {
      EXPECT_NEAR(t, k * period, 1e-12);
    }
    const auto c = static_cast<Eigen::Index>(k);
    const double half = T / 2;
    const double x1 = t < half ? t * t / 2 : 1 - (T - t) * (T - t) / 2;
    const double x2 = t < half ? t : T - t;
    worst_state = std::max(
        {worst_state, std::abs(samples.states(0, c) - x1), std::abs(samples.states(1, c) - x2)});
    // Away from the switch (its smoothing at eps = 1e-5 is a few ms wide) the control is on its
    // bounds.
    if (std::abs(t - half) > 0.02 && std::abs(samples.controls(0, c) - (t < half ? 1 : -1)) > 1e-6)
      ++wrong_controls;
    // u is the minimiser of H for the sampled costates: clamp(-sigma / eps) with sigma = lam2.
    EXPECT_EQ(samples.switching(0, c), samples.costates(1, c));
    EXPECT_NEAR(samples.controls(0, c), std::clamp(-samples.costates(1, c) / s.eps, -1.0, 1.0),
                1e-12);
  }
  // The smoothed switch at eps = 1e-5 moves the states by 5e-6 from the bang-bang motion.
  EXPECT_LT(worst_state, 2e-5);
  EXPECT_EQ(wrong_controls, 0);
  // The ends are the solution's end nodes.
  EXPECT_NEAR((samples.states.col(0) - s.states.col(0)).norm(), 0.0, 1e-12);
  const Eigen::Index last = s.states.cols() - 1;
  EXPECT_NEAR((samples.states.rightCols(1) - s.states.col(last)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((samples.costates.rightCols(1) - s.costates.col(last)).norm(), 0.0, 1e-12);
}

TEST(SolutionSamples, RefusesWhatItCannotSample) {
  testing::DoubleIntegratorDynamics dynamics;
  const ocp::TimeEnergyProblem problem = unit_move();
  EXPECT_THROW(sample_solution(dynamics, problem, IndirectSolution{}, 0.1), InvalidArgument);
  const IndirectSolution s = solve_time_energy(dynamics, problem, from_eps_one(0.5));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_THROW(sample_solution(dynamics, problem, s, -1.0), InvalidArgument);
  EXPECT_THROW(sample_solution(dynamics, problem, s, 1e-6, 1000), InvalidArgument);
  EXPECT_THROW(sample_solution(dynamics, problem, s, 1e-300), InvalidArgument);
  const SolutionSamples two = sample_solution(dynamics, problem, s, 1e10);
  ASSERT_EQ(two.time.size(), 2u);
  EXPECT_EQ(two.time[0], 0.0);
  EXPECT_EQ(two.time[1], s.final_time);
  EXPECT_NO_THROW(sample_solution(dynamics, problem, s, 0.01, 1000));
}

}  // namespace
}  // namespace mintime::indirect
