// Paper 002's trends (docs/reproductions/kim-shin.md): exact agreement is not expected (the
// paper's kinematics and definitions are incomplete), the trends must hold.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mintime/reproduce/kim_shin.hpp"

namespace mintime::reproduce {
namespace {

const Reproduction& reproduction() {
  // Without the minimum-time solves: each test runs in its own process and the trends do not
  // need them (test_kim_shin_minimum_time.cpp checks those).
  static const Reproduction r = [] {
    KimShinSettings settings;
    settings.minimum_time = false;
    return reproduce_kim_shin(settings);
  }();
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

std::string joint(int i) {
  return "overshoot joint " + std::to_string(i);
}

TEST(KimShin, SettlingTimesOfThePublishedOrder) {
  for (const char* c : {"I", "II", "III"}) {
    const auto& r = record(std::string("Table 2, case ") + c + ": settling time");
    ASSERT_TRUE(r.published.has_value());
    ASSERT_TRUE(std::isfinite(r.computed)) << c;
    EXPECT_GT(r.computed / *r.published, 0.5) << c;
    EXPECT_LT(r.computed / *r.published, 2.0) << c;
  }
  // The published numbers themselves, so a change of the table cannot move the goalposts.
  EXPECT_EQ(*record("Table 2, case I: settling time").published, 0.11);
  EXPECT_EQ(*record("Table 2, case II: settling time").published, 0.19);
  EXPECT_EQ(*record("Table 2, case III: settling time").published, 0.31);
  EXPECT_TRUE(std::isfinite(computed("Case II, 2.25 kg payload: settling time")));
}

TEST(KimShin, OvershootGrowsWithTheSamplingInterval) {
  const auto tag = [](const char* dt) { return std::string("Table 4, dT = ") + dt + " s: "; };
  double fine = 0.0, coarse = 0.0;
  for (int i = 1; i <= 3; ++i) {
    const double at_1ms = computed(tag("0.001") + joint(i));
    const double at_20ms = computed(tag("0.02") + joint(i));
    EXPECT_GT(at_20ms, at_1ms + 1.0) << "joint " << i;  // at least a point of percentage more
    fine += at_1ms + computed(tag("0.002") + joint(i));
    coarse += computed(tag("0.01") + joint(i)) + at_20ms;
  }
  EXPECT_GT(coarse, 3.0 * fine);
}

TEST(KimShin, ApproachesTimeOptimalAsLambdaGrows) {
  const auto tag = [](const char* lambda) {
    return std::string("Table 3, lambda = ") + lambda + ": ";
  };
  const char* lambdas[] = {"10", "100", "1000", "100000"};
  double previous = INFINITY;
  for (const char* l : lambdas) {
    const double arrival = computed(tag(l) + "predicted arrival at t = 0");
    EXPECT_LT(arrival, previous) << "lambda " << l;
    previous = arrival;
  }
  const double limit =
      computed("Table 3, lambda = 1e9 (time-optimal limit): predicted arrival at t = 0");
  EXPECT_NEAR(previous, limit, 0.01 * limit);
  // Closed loop: faster with more weight on time, and near the time-optimal limit at the end.
  EXPECT_GT(computed(tag("10") + "settling time"), computed(tag("1000") + "settling time"));
  EXPECT_NEAR(computed(tag("100000") + "settling time"),
              computed("Table 3, lambda = 1e9 (time-optimal limit): settling time"), 0.1 * limit);
  // The paper's observation: slightly more overshoot as lambda grows (joint 1 carries it).
  EXPECT_LT(computed(tag("10") + joint(1)), computed(tag("1000") + joint(1)));
  EXPECT_LT(computed(tag("100") + joint(1)), computed(tag("100000") + joint(1)));
}

TEST(KimShin, WritesTheFigureSeries) {
  int curves = 0, responses = 0;
  for (const auto& s : reproduction().series) {
    ASSERT_FALSE(s.table.rows.empty()) << s.name;
    if (s.name.rfind("switching_curves_", 0) == 0) ++curves;
    if (s.name.rfind("response_case_", 0) == 0) ++responses;
  }
  EXPECT_EQ(curves, 3);
  EXPECT_EQ(responses, 4 + 5);  // Table 2's three, the loaded case II, Table 4's five
}

}  // namespace
}  // namespace mintime::reproduce
