#pragma once

#include <Eigen/Core>
#include <random>

#include "mintime/models/serial_chain.hpp"

namespace mintime::testing {

/// The seed every randomised model test uses (printed in failure messages).
inline constexpr unsigned kSeed = 20240613;

/// Joint positions within +-pi (revolute) or +-0.1 m (prismatic).
inline Eigen::VectorXd random_configuration(const models::SerialChain& chain, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    q[i] = unit(rng) * (chain.joints[i].type == models::JointType::revolute ? 3.14159 : 0.1);
  return q;
}

inline Eigen::VectorXd random_vector(int n, double scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = scale * unit(rng);
  return v;
}

}  // namespace mintime::testing
