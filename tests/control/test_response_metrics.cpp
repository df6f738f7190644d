#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/control/response_metrics.hpp"
#include "mintime/core/error.hpp"

namespace mintime::control {
namespace {

template <class F, class DF>
ScalarSignal sample(F f, DF df, double t_end, double step) {
  ScalarSignal s;
  for (double t = 0.0; t <= t_end + 1e-12; t += step) {
    s.t.push_back(t);
    s.value.push_back(f(t));
    s.rate.push_back(df(t));
  }
  return s;
}

/// Last time |f| > band on [0, t_end], by a fine scan and bisection of the analytic function.
template <class F>
double brute_force_exit(F f, double band, double t_end) {
  const int n = 2'000'000;
  for (int i = n; i-- > 0;) {
    const double a = t_end * i / n, b = t_end * (i + 1) / n;
    if (std::abs(f(a)) > band && std::abs(f(b)) <= band) {
      double lo = a, hi = b;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (std::abs(f(mid)) > band ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
  }
  return 0.0;
}

TEST(SettlingTime, ExponentialDecayHasClosedForm) {
  const auto s = sample([](double t) { return std::exp(-t); },
                        [](double t) { return -std::exp(-t); }, 10.0, 0.05);
  for (double fraction : {0.02, 0.01, 0.005})
    EXPECT_NEAR(settling_time(s, 0.0, -1.0, fraction), -std::log(fraction), 1e-6) << fraction;
}

// The exit happens between grid points: the answer must come from the dense output, not the grid.
TEST(SettlingTime, UnderdampedSignalBetweenGridPoints) {
  const auto f = [](double t) { return std::exp(-0.8 * t) * std::cos(9.0 * t); };
  const auto df = [](double t) {
    return std::exp(-0.8 * t) * (-0.8 * std::cos(9.0 * t) - 9.0 * std::sin(9.0 * t));
  };
  const auto s = sample(f, df, 8.0, 0.01);
  for (double fraction : {0.02, 0.01, 0.005}) {
    const double expected = brute_force_exit(f, fraction, 8.0);
    const double got = settling_time(s, 0.0, -1.0, fraction);
    EXPECT_NEAR(got, expected, 1e-7) << fraction;
    // and it is not a grid point
    EXPECT_GT(std::abs(got / 0.01 - std::round(got / 0.01)), 1e-3);
  }
}

TEST(SettlingTime, TargetAndSignConventions) {
  // From 3 up to 5 with a first-order lag: band 2% of the move of 2.
  const auto s = sample([](double t) { return 5.0 - 2.0 * std::exp(-2.0 * t); },
                        [](double t) { return 4.0 * std::exp(-2.0 * t); }, 6.0, 0.02);
  EXPECT_NEAR(settling_time(s, 5.0, 2.0, 0.02), std::log(50.0) / 2.0, 1e-6);
  // Never outside the band: settled at once.
  const auto flat = sample([](double) { return 1e-4; }, [](double) { return 0.0; }, 1.0, 0.1);
  EXPECT_EQ(settling_time(flat, 0.0, 1.0, 0.02), 0.0);
  // Outside at the end: not settled.
  const auto slow = sample([](double t) { return std::exp(-t); },
                           [](double t) { return -std::exp(-t); }, 2.0, 0.1);
  EXPECT_TRUE(std::isnan(settling_time(slow, 0.0, -1.0, 0.02)));
}

TEST(Overshoot, LocatesTheExtremumExactly) {
  const auto f = [](double t) { return std::exp(-0.8 * t) * std::cos(9.0 * t); };
  const auto df = [](double t) {
    return std::exp(-0.8 * t) * (-0.8 * std::cos(9.0 * t) - 9.0 * std::sin(9.0 * t));
  };
  const auto s = sample(f, df, 6.0, 0.02);
  // First minimum: tan(9 t) = -0.8/9 shifted by pi.
  const double t_min = (std::numbers::pi - std::atan(0.8 / 9.0)) / 9.0;
  EXPECT_NEAR(overshoot_percent(s, 0.0, -1.0), -100.0 * f(t_min), 1e-5);
  const auto monotone = sample([](double t) { return std::exp(-t); },
                               [](double t) { return -std::exp(-t); }, 5.0, 0.1);
  EXPECT_EQ(overshoot_percent(monotone, 0.0, -1.0), 0.0);
}

TEST(ControlEffort, PiecewiseLinearIntegralIsExact) {
  Trajectory trajectory(1, 1);
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  const double u[] = {2.0, -2.0, -2.0, 1.0};  // a zero crossing inside the first segment
  for (int i = 0; i < 4; ++i) trajectory.append(i, x, x, Eigen::VectorXd::Constant(1, u[i]));
  const ControlEffort effort = control_effort(trajectory);
  EXPECT_DOUBLE_EQ(effort.peak, 2.0);
  // |u|: two triangles of area 0.5 in [0,1]; 2 on [1,2]; from -2 to 1 on [2,3]: 2/3 + 1/6.
  EXPECT_NEAR(effort.integral, 1.0 + 2.0 + 4.0 / 6.0 + 1.0 / 6.0, 1e-14);
}

TEST(Metrics, RejectBadArguments) {
  const auto s = sample([](double t) { return std::exp(-t); },
                        [](double t) { return -std::exp(-t); }, 10.0, 0.1);
  EXPECT_THROW(settling_time(s, 0.0, -1.0, -0.02), InvalidArgument);
  EXPECT_THROW(settling_time(s, 0.0, -1.0, 1.5), InvalidArgument);
  EXPECT_THROW(settling_time(s, 0.0, 0.0, 0.02), InvalidArgument);
  EXPECT_THROW(settling_time(s, std::nan(""), -1.0, 0.02), InvalidArgument);
  EXPECT_THROW(overshoot_percent(s, 0.0, 0.0), InvalidArgument);
}

}  // namespace
}  // namespace mintime::control
