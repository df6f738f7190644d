#pragma once

// Random rest-to-rest moves of the PUMA 600's first three joints for the NMTF robustness tests.

#include <Eigen/Core>
#include <numbers>
#include <random>

namespace mintime::testing {

struct PumaMove {
  Eigen::VectorXd q0, qf;  ///< [rad]
  double payload;          ///< [kg]
};

/// Joint ranges of the PUMA 560/600 family: q1 in [-160, 160] deg, q2 in [-225, 45] deg,
/// q3 in [-45, 225] deg; payload uniform in [0, 2.25] kg (the paper's maximum load).
inline PumaMove random_puma_move(std::mt19937& rng) {
  constexpr double deg = std::numbers::pi / 180.0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PumaMove m;
  m.payload = 2.25 * unit(rng);
  const auto draw = [&] {
    Eigen::VectorXd q(3);
    q << (-160.0 + 320.0 * unit(rng)) * deg, (-225.0 + 270.0 * unit(rng)) * deg,
        (-45.0 + 270.0 * unit(rng)) * deg;
    return q;
  };
  m.q0 = draw();
  m.qf = draw();
  return m;
}

}  // namespace mintime::testing
