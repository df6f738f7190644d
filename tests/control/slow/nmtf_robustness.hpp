#pragma once

// Shared body of the NMTF robustness tests: random moves over the PUMA workspace (fixed seed),
// every one must settle, stay finite and end near its target; the worst case is printed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "mintime/control/nmtf_simulation.hpp"
#include "mintime/models/presets.hpp"
#include "support/puma_moves.hpp"
#include "support/random_state.hpp"

namespace mintime::control {

inline void check_random_puma_moves(int count, double duration, const NmtfSettings& settings) {
  std::mt19937 rng(testing::kSeed);
  const Eigen::VectorXd upper = Eigen::Vector3d(300.0, 400.0, 200.0);
  double worst_settling = 0.0, worst_excursion = 0.0, worst_fuel = 0.0;
  int worst_move = -1;
  long limited = 0;
  for (int k = 0; k < count; ++k) {
    const testing::PumaMove m = testing::random_puma_move(rng);
    const models::SerialChain chain = models::puma600_three_joints(m.payload);
    NmtfController controller(chain, -upper, upper, m.qf, settings);
    NmtfSimulationOptions options;
    options.duration = duration;
    const NmtfRun run = simulate_nmtf(chain, controller, m.q0, options);
    const std::string where =
        "seed " + std::to_string(testing::kSeed) + ", move " + std::to_string(k);
    ASSERT_TRUE(run.finite) << where;
    ASSERT_EQ(run.loop.status, Status::success) << where << ": " << run.loop.message;
    EXPECT_TRUE(run.settled()) << where << " final error " << run.final_error;
    limited += run.authority_limited_samples;
    if (run.settled() && run.settling_time > worst_settling) {
      worst_settling = run.settling_time;
      worst_move = k;
    }
    // Overshoot in radians (a percentage of a tiny move says little).
    for (int i = 0; i < 3; ++i)
      if (std::abs(run.move[i]) > 1e-12)
        worst_excursion =
            std::max(worst_excursion, run.overshoot_percent[i] / 100.0 * std::abs(run.move[i]));
    worst_fuel = std::max(worst_fuel, run.fuel_to_settle);
  }
  std::cout << "seed " << testing::kSeed << ", " << count << " random PUMA moves: worst settling "
            << worst_settling << " s (move " << worst_move << "), largest overshoot "
            << worst_excursion << " rad, largest fuel to settle " << worst_fuel
            << " N m s, samples with authority limited " << limited << "\n";
}

}  // namespace mintime::control
