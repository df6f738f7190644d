// Paper 001 reproduced on a reduced study: every solution passes its self-checks, T* falls as the
// bound and eps grow looser, and the bound that gives the published T* is a plausible motor voltage.
#include <gtest/gtest.h>

#include <map>

#include "mintime/reproduce/pedro.hpp"

namespace mintime::reproduce {
namespace {

std::map<std::string, double> computed(const Reproduction& r) {
  std::map<std::string, double> out;
  for (const auto& record : r.records) out[record.quantity] = record.computed;
  return out;
}

TEST(PedroReproduction, SolutionsCheckThemselvesAndFollowTheTrends) {
  PedroSettings settings;
  settings.round_bounds = {24.0};
  settings.eps_floor = 5e-4;
  const Reproduction r = reproduce_pedro(settings);
  const auto value = computed(r);
  for (const auto& record : r.records) {
    if (record.quantity.rfind("self-check: final-state", 0) == 0 ||
        record.quantity.rfind("self-check: max |H|", 0) == 0) {
      EXPECT_LT(record.computed, 1e-6) << record.quantity;
    }
    if (record.quantity.rfind("self-check: minimum", 0) == 0) {
      EXPECT_LT(record.computed, 1e-9) << record.quantity;
    }
    if (record.tolerance && record.published) {
      EXPECT_NEAR(record.computed, *record.published, *record.tolerance * *record.published)
          << record.quantity;
    }
  }
  const double t12 = value.at("T* at eps = 0.002, |u| <= 12 V");
  const double t24 = value.at("T* at eps = 0.002, |u| <= 24 V");
  EXPECT_LT(t24, t12);
  // A tighter bound is needed for the published, slower motion; a motor of this class runs on
  // a few volts to a few tens of volts.
  const double bound = value.at("voltage bound that gives the published T*");
  EXPECT_GT(bound, 3.0);
  EXPECT_LT(bound, 12.0);
  EXPECT_EQ(value.at("T* falls monotonically as eps falls (1 = yes)"), 1.0);
  EXPECT_LE(value.at("smallest eps reached"), 5e-4);
  EXPECT_LT(value.at("T* at the smallest eps, +-12 V"), t12);
  // The figures' responses are there and start at rest at the origin.
  bool found = false;
  for (const auto& series : r.series) {
    if (series.name != "solution_matched") continue;
    found = true;
    ASSERT_FALSE(series.table.rows.empty());
    EXPECT_EQ(series.table.columns.front(), "t");
    for (std::size_t c = 1; c < 5; ++c) EXPECT_NEAR(series.table.rows.front()[c], 0.0, 1e-12);
  }
  EXPECT_TRUE(found);
}

TEST(PedroReproduction, RejectsBadSettings) {
  PedroSettings bad;
  bad.arm.voltage_bound = -1.0;
  EXPECT_THROW(reproduce_pedro(bad), InvalidArgument);
  PedroSettings floor;
  floor.eps_floor = 0.01;  // above eps_end
  EXPECT_THROW(reproduce_pedro(floor), InvalidArgument);
}

}  // namespace
}  // namespace mintime::reproduce
