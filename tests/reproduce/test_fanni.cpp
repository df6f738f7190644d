// Paper 003's published numbers, each with its stated tolerance (docs/reproductions/fanni.md).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "mintime/control/optimal_pole_pd.hpp"
#include "mintime/reproduce/fanni.hpp"

namespace mintime::reproduce {
namespace {

const Reproduction& reproduction() {
  static const Reproduction r = reproduce_fanni();
  return r;
}

const io::ReproductionRecord& record(const std::string& quantity) {
  for (const auto& r : reproduction().records)
    if (r.quantity == quantity) return r;
  throw std::runtime_error("no record named '" + quantity + "'");
}

double computed(const std::string& quantity) {
  return record(quantity).computed;
}

/// |computed - published| <= tolerance |published|, with the published value written here again
/// so that a change in the reproduction's table cannot move the goalposts.
void expect_published(const std::string& quantity, double published, double tolerance) {
  const auto& r = record(quantity);
  ASSERT_TRUE(r.published.has_value()) << quantity;
  EXPECT_EQ(*r.published, published) << quantity;
  EXPECT_NEAR(r.computed, published, tolerance * std::abs(published)) << quantity;
}

TEST(Fanni, StructuralNumbersWithinHalfAPercent) {
  expect_published("rigid: rho (eq 3)", 1.414, 0.005);
  expect_published("flexible: b1^2/b0^2", 4.183, 0.005);
  expect_published("flexible: t_f (eqs 9-10)", 0.1125, 0.005);
  expect_published("flexible: t_a (eqs 9-10)", 3.5e-4, 0.005);
  expect_published("flexible: s1 y1 (eq 14)", 0.15888, 0.005);
  expect_published("flexible: s1 y2 (eq 14)", -5.2694, 0.005);
  expect_published("flexible: s2 y1 (eq 14)", 0.15708, 0.005);
  expect_published("flexible: s2 y2 (eq 14)", -5.0445, 0.005);
  expect_published("flexible: s3 y1 (eq 14)", 0.15528, 0.005);
  expect_published("flexible: s3 y2 (eq 14)", -5.2694, 0.005);
  expect_published("flexible: rho1 (eq 15)", 124.9, 0.005);
  expect_published("flexible: rho2 (eq 15)", 33.9, 0.005);
  expect_published("optimal-pole PD: fast pole", -834.0, 0.005);
  expect_published("optimal-pole PD: real part of the triple pole", -519.0, 0.005);
}

// The paper prints k = 69 and rho = 145 for the optimal-pole gains. Ours are k = 69.69 and
// rho = 143.36 (1.0 % and 1.1 % off), yet they reproduce the published poles within 0.06 % and
// the published settling time within 0.1 %. The triple root is ill-conditioned: the printed,
// rounded gains put the poles at -818 +- 296i and -366 +- 144i, far from the published poles. So
// the printed gains are rounded values of ours; their product k_p = 10005 agrees within 0.5 %.
TEST(Fanni, OptimalPoleGainsArePrintedRounded) {
  const double k = computed("optimal-pole PD: k = k_v");
  const double rho = computed("optimal-pole PD: rho = k_p/k_v");
  EXPECT_NEAR(k, 69.69, 0.01);
  EXPECT_NEAR(rho, 143.36, 0.01);
  expect_published("optimal-pole PD: k_p = k rho", 69.0 * 145.0, 0.005);
  EXPECT_NEAR(computed("optimal-pole PD: k_p = k rho"), k * rho, 1e-9 * k * rho);
  const auto arm = models::FlexibleArm::from_data(FanniSettings{}.arm);
  const auto printed = control::closed_loop_poles(arm, 69.0 * 145.0, 69.0);
  EXPECT_GT(std::abs(printed[3].real() - -519.0), 100.0);
}

TEST(Fanni, SettlingTimesOfFigures7To12WithinOnePercent) {
  expect_published("Fig 8: double-line PD 2% t_s", 0.1006, 0.01);
  expect_published("Fig 10: single-line PD 2% t_s", 0.1021, 0.01);
  expect_published("Fig 11: rigid PD on the flexible arm 2% t_s", 0.1187, 0.01);
  expect_published("Fig 12: optimal-pole PD 2% t_s", 0.4722, 0.01);
}

TEST(Fanni, Table1WithinOnePercent) {
  expect_published("Table 1, 2%: t_s of time-optimal PD (k = 300)", 2.544, 0.01);
  expect_published("Table 1, 1%: t_s of time-optimal PD (k = 300)", 2.623, 0.01);
  expect_published("Table 1, 0.5%: t_s of time-optimal PD (k = 300)", 2.676, 0.01);
  expect_published("Table 1, 2%: optimal rho", 1.455, 0.01);
  expect_published("Table 1, 1%: optimal rho", 1.4337, 0.01);
  expect_published("Table 1, 0.5%: optimal rho", 1.4232, 0.01);
  expect_published("Table 1, 2%: optimal t_s", 2.457, 0.01);
  expect_published("Table 1, 1%: optimal t_s", 2.56, 0.01);
  expect_published("Table 1, 0.5%: optimal t_s", 2.636, 0.01);
}

// Settling time is flat in k: our tuned gains must do at least as well as the published ones.
TEST(Fanni, TunedGainsAreNoWorseThanThePublishedOnes) {
  for (const char* band : {"2%", "1%", "0.5%"}) {
    const std::string tag = std::string("Table 1, ") + band + ": ";
    EXPECT_LE(computed(tag + "optimal t_s"), computed(tag + "t_s at the published optimal gains"))
        << band;
  }
  EXPECT_LE(computed("Table 2: bang-bang + PD ([6,8]) 2% t_s"),
            computed("Table 2: bang-bang + PD 2% t_s at the published gains"));
}

TEST(Fanni, Table2WithinOnePercent) {
  expect_published("Table 2: double-line PD 2% t_s", 0.1188, 0.01);
  expect_published("Table 2: single-line PD 2% t_s", 0.1309, 0.01);
  expect_published("Table 2: optimal-pole PD ([5]) 2% t_s", 0.4146, 0.01);
  expect_published("Table 2: bang-bang + PD ([6,8]) 2% t_s", 0.1349, 0.01);
  expect_published("Table 2: bang-bang + PD tuned rho at the published k", 134.5193, 0.01);
}

// The ranking the paper draws from Table 2: double line < single line < [6,8] < [5].
TEST(Fanni, Table2Ranking) {
  const double double_line = computed("Table 2: double-line PD 2% t_s");
  const double single_line = computed("Table 2: single-line PD 2% t_s");
  const double bang_bang_pd = computed("Table 2: bang-bang + PD ([6,8]) 2% t_s");
  const double optimal_pole = computed("Table 2: optimal-pole PD ([5]) 2% t_s");
  EXPECT_LT(double_line, single_line);
  EXPECT_LT(single_line, bang_bang_pd);
  EXPECT_LT(bang_bang_pd, optimal_pole);
}

// Fig 14: "for 10 % to 30 % uncertainty in b0 the increase in settling time is only 5 % to 18 %".
// We get 2.8 % at +10 % and 18.6 % at +30 %; the text is read off a figure, so only the range is
// tested: every increase stays below 20 % and grows with the error.
TEST(Fanni, Fig14RobustnessRange) {
  const double at10 = computed("Fig 14: t_s increase, plant b0 +10 %");
  const double at20 = computed("Fig 14: t_s increase, plant b0 +20 %");
  const double at30 = computed("Fig 14: t_s increase, plant b0 +30 %");
  EXPECT_GT(at10, 0.0);
  EXPECT_LT(at10, at20);
  EXPECT_LT(at20, at30);
  EXPECT_LT(at30, 20.0);
  EXPECT_NEAR(at30, 18.0, 0.05 * 18.0);
}

TEST(Fanni, EveryPublishedNumberIsReported) {
  int published = 0;
  for (const auto& r : reproduction().records) {
    if (r.published) ++published;
    if (r.tolerance) {
      EXPECT_TRUE(r.published.has_value()) << r.quantity;
    }
  }
  EXPECT_GE(published, 45);
  EXPECT_FALSE(reproduction().series.empty());
}

}  // namespace
}  // namespace mintime::reproduce
