// The true minimum time of paper 002's three moves (indirect solver on the PUMA 600 with gravity):
// each solution passes its own checks, the torques approach bang-bang, and no feedback law can
// settle faster than the minimum time of the same move, so the NMTF controller's settling times
// (Table 2) must lie above it.
#include <gtest/gtest.h>

#include <array>
#include <numbers>

#include "mintime/reproduce/kim_shin.hpp"

namespace mintime::reproduce {
namespace {

TEST(KimShinMinimumTime, TableTwoMovesSolveAndBoundTheControllersSettlingTimes) {
  const double deg = std::numbers::pi / 180.0;
  struct Move {
    std::array<double, 3> q0, qf;  // [deg]
  };
  const std::array<Move, 3> moves{{{{60.0, -80.0, 80.0}, {40.0, -90.0, 90.0}},
                                   {{45.0, -30.0, 150.0}, {0.0, -60.0, 210.0}},
                                   {{-45.0, 45.0, 60.0}, {0.0, -45.0, 150.0}}}};
  KimShinSettings settings;
  settings.minimum_time = false;
  settings.table3_lambdas = {};
  settings.table4_periods = {};
  const Reproduction r = reproduce_kim_shin(settings);
  const char* names[3] = {"I", "II", "III"};
  double previous = 0.0;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d q0(moves[c].q0[0], moves[c].q0[1], moves[c].q0[2]);
    const Eigen::Vector3d qf(moves[c].qf[0], moves[c].qf[1], moves[c].qf[2]);
    const PumaMinimumTime t = puma_minimum_time(q0 * deg, qf * deg);
    ASSERT_EQ(t.status, Status::success) << "case " << names[c] << ": " << t.message;
    EXPECT_LT(t.final_state_error, 1e-6) << names[c];
    EXPECT_LT(t.max_abs_hamiltonian, 1e-6) << names[c];
    EXPECT_GT(t.saturated_share, 0.5) << names[c];  // close to bang-bang at eps = 2e-4
    double settling = 0.0;
    for (const auto& record : r.records)
      if (record.quantity == std::string("Table 2, case ") + names[c] + ": settling time")
        settling = record.computed;
    EXPECT_GT(settling, t.final_time) << names[c];
    // Larger moves take longer: the cases are ordered by their slowest joint's travel.
    EXPECT_GT(t.final_time, previous) << names[c];
    previous = t.final_time;
  }
}

}  // namespace
}  // namespace mintime::reproduce
