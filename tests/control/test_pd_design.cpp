#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mintime/control/gain_tuning.hpp"
#include "mintime/control/optimal_pole_pd.hpp"
#include "mintime/control/time_optimal_pd.hpp"
#include "mintime/core/error.hpp"
#include "mintime/ocp/rigid_time_optimal.hpp"

namespace mintime::control {
namespace {

const models::FlexibleArmData kPaperArm{0.151, 211.5, 92.9, 15.0};

// Eq 3's line passes through the bang-bang switching point (paper 003, Fig 3).
TEST(RigidTimeOptimalPd, LinePassesThroughTheSwitchingPoint) {
  for (double x0 : {10.0, -4.0, 0.3}) {
    const models::DoubleIntegrator servo{2.5, 7.0};
    const auto optimal = ocp::rigid_rest_to_rest(servo, x0);
    const double rho = rigid_time_optimal_rho(2.5, 7.0, x0);
    EXPECT_NEAR(rho * optimal.switching_position + optimal.switching_velocity, 0.0, 1e-12);
  }
  EXPECT_NEAR(rigid_time_optimal_rho(1.0, 5.0, 10.0), std::sqrt(2.0), 1e-15);
}

// Eq 15's lines pass through the switching points they are built from.
TEST(FlexiblePdDesign, LinesPassThroughTheirSwitchingPoints) {
  const auto arm = models::FlexibleArm::from_data(kPaperArm);
  for (double y0 : {std::numbers::pi / 10, -0.5, 1.2}) {
    const FlexiblePdDesign d = design_flexible_pd(arm, y0);
    const auto& s = d.bang_bang.switching_points;
    const double sigma_A = d.rho1 * (s[0].y1 - s[1].y1) + (s[0].y2 - s[1].y2);
    const double sigma_B = d.rho2 * s[2].y1 + s[2].y2;
    EXPECT_NEAR(sigma_A, 0.0, 1e-9 * std::abs(s[0].y2));
    EXPECT_NEAR(sigma_B, 0.0, 1e-12 * std::abs(s[2].y2));
    EXPECT_NEAR(d.rho_single * d.average_point.y1 + d.average_point.y2, 0.0, 1e-12);
  }
}

TEST(SamplingLimits, Eqs4And5) {
  EXPECT_NO_THROW(check_sampling_limits({300.0, 1.414}, 1.0, 0.006));
  EXPECT_THROW(check_sampling_limits({300.0, 1.414}, 1.0, 0.007), InvalidArgument);  // k
  EXPECT_THROW(check_sampling_limits({1.0, 250.0}, 1.0, 0.01), InvalidArgument);     // rho
  EXPECT_THROW(check_sampling_limits({1.0, 1.0}, 1.0, 0.0), InvalidArgument);
  // The rigid design refuses a period too long for its gains: k = 300 needs T < 2/300 s.
  const models::DoubleIntegrator servo{1.0, 5.0};
  EXPECT_NO_THROW(rigid_time_optimal_pd(servo, 10.0, 300.0, 0.006));
  EXPECT_THROW(rigid_time_optimal_pd(servo, 10.0, 300.0, 0.01), InvalidArgument);
  EXPECT_THROW(check_sampling_limits({1.0, 1.0}, -1.0, 0.01), InvalidArgument);
  try {
    check_sampling_limits({300.0, 1.414}, 1.0, 0.01);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("2/(b T)"), std::string::npos) << e.what();
  }
}

double spectral_abscissa(const models::FlexibleArm& arm, double kp, double kv) {
  double worst = -1e300;
  for (auto p : closed_loop_poles(arm, kp, kv)) worst = std::max(worst, p.real());
  return worst;
}

// No nearby gains move the slowest pole further left (checked on a ring of perturbations).
void expect_local_optimum(const models::FlexibleArm& arm, const OptimalPolePd& r) {
  const double best = spectral_abscissa(arm, r.kp, r.kv);
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * std::numbers::pi * i / 64;
    for (double size : {1e-3, 1e-2}) {
      const double kp = r.kp * (1 + size * std::cos(a)), kv = r.kv * (1 + size * std::sin(a));
      // Slack: eigenvalues of a triple root carry an error of order eps^(1/3).
      EXPECT_GE(spectral_abscissa(arm, kp, kv), best - 1e-5 * std::abs(best)) << "angle " << a;
    }
  }
}

TEST(OptimalPolePd, ClosedFormWhenTheRatioIsAtMostFour) {
  const auto arm = models::FlexibleArm::from_data({0.151, 150.0, 92.9, 15.0});  // ratio 1.6
  const OptimalPolePd r = optimal_pole_pd(arm);
  ASSERT_TRUE(r.closed_form);
  for (auto p : r.poles) EXPECT_NEAR(p.real(), r.poles[0].real(), 1e-5 * std::abs(p));
  expect_local_optimum(arm, r);
}

TEST(OptimalPolePd, TriplePoleWhenTheRatioExceedsFour) {
  const auto arm = models::FlexibleArm::from_data(kPaperArm);  // ratio 4.183
  const OptimalPolePd r = optimal_pole_pd(arm);
  ASSERT_FALSE(r.closed_form);
  const double triple = r.poles[3].real();
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(r.poles[i].real(), triple, 1e-4 * std::abs(triple));
  EXPECT_LT(r.poles[0].real(), 1.2 * triple);  // the fourth pole is well to the left
  expect_local_optimum(arm, r);
}

TEST(OptimalPolePd, LargePoleToZeroRatios) {
  for (double ratio : {10.0, 30.0, 100.0}) {
    const auto arm = models::FlexibleArm::from_data({0.151, 92.9 * ratio, 92.9, 15.0});
    const OptimalPolePd r = optimal_pole_pd(arm);
    const double triple = r.poles[3].real();
    for (int i = 1; i < 4; ++i)
      EXPECT_NEAR(r.poles[i].real(), triple, 1e-3 * std::abs(triple)) << ratio;
    EXPECT_LE(r.poles[0].real(), triple) << ratio;
  }
}

TEST(OptimalPolePd, BothBranchesMeetAtRatioFour) {
  // P/Z = sqrt(5) gives b1^2/b0^2 = 4 where the closed form's double pairs become a quadruple root.
  const double Z = 90.0;
  const auto at = [&](double ratio) {
    return optimal_pole_pd(models::FlexibleArm::from_data({0.2, Z * ratio, Z, 10.0}));
  };
  const OptimalPolePd below = at(std::sqrt(5.0) * (1 - 1e-7)),
                      above = at(std::sqrt(5.0) * (1 + 1e-7));
  EXPECT_TRUE(below.closed_form);
  EXPECT_FALSE(above.closed_form);
  EXPECT_NEAR(below.kp, above.kp, 1e-4 * below.kp);
  EXPECT_NEAR(below.kv, above.kv, 1e-3 * below.kv);
}

TEST(GainTuning, FindsTheMinimumOfASmoothFunction) {
  const auto f = [](const PdGains& g) {
    return std::pow(std::log(g.k / 50.0), 2) + 3 * std::pow(std::log(g.rho / 2.0), 2) + 1.0;
  };
  const TuningResult r = tune_pd_gains(f, {300.0, 1.0});
  EXPECT_EQ(r.status, Status::success) << r.message;
  EXPECT_NEAR(r.gains.k, 50.0, 1e-3 * 50);
  EXPECT_NEAR(r.gains.rho, 2.0, 1e-3 * 2);
  EXPECT_LE(r.objective, r.start_objective);
  TuningOptions rho_only;
  rho_only.tune_k = false;
  const TuningResult fixed = tune_pd_gains(f, {300.0, 1.0}, rho_only);
  EXPECT_EQ(fixed.gains.k, 300.0);
  EXPECT_NEAR(fixed.gains.rho, 2.0, 1e-3 * 2);
}

TEST(GainTuning, RejectsMisuse) {
  const auto f = [](const PdGains&) { return 1.0; };
  EXPECT_THROW(tune_pd_gains(f, {-1.0, 1.0}), InvalidArgument);
  EXPECT_THROW(tune_pd_gains(f, {1.0, 0.0}), InvalidArgument);
  TuningOptions bad;
  bad.max_evaluations = 0;
  EXPECT_THROW(tune_pd_gains(f, {1.0, 1.0}, bad), InvalidArgument);
  EXPECT_THROW(tune_pd_gains([](const PdGains&) { return std::nan(""); }, {1.0, 1.0}),
               InvalidArgument);
}

}  // namespace
}  // namespace mintime::control
