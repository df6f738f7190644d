// path_energy on the double integrator x'' = u, whose cubic rest-to-rest path from 0 to 1 over T
// is driven by u = (6 / T^2)(1 - 2 t / T): (1/2) int u^2 dt = 6 / T^3 in closed form (also the
// minimum energy, the cubic being its optimal path). Simpson's rule is exact for u^2 quadratic.
#include <gtest/gtest.h>

#include "mintime/core/error.hpp"
#include "mintime/indirect/path_energy.hpp"
#include "support/double_integrator_dynamics.hpp"

namespace mintime::indirect {
namespace {

ocp::TimeEnergyProblem unit_move(double bound) {
  return {Eigen::Vector2d(0, 0),
          Eigen::Vector2d(1, 0),
          Eigen::VectorXd::Constant(1, -bound),
          Eigen::VectorXd::Constant(1, bound),
          {}};
}

// x = 3 s^2 - 2 s^3 at s = t / T, and `slip` added to the velocity's rate (no motion then).
StatePath cubic(double slip = 0.0) {
  return [slip](double s, double T, Eigen::VectorXd& x, Eigen::VectorXd& rate) {
    x = Eigen::Vector2d(3 * s * s - 2 * s * s * s, (6 * s - 6 * s * s) / T);
    rate = Eigen::Vector2d(x[1] + slip, (6 - 12 * s) / (T * T));
  };
}

TEST(PathEnergy, CubicPathOfTheDoubleIntegratorInClosedForm) {
  testing::DoubleIntegratorDynamics dynamics;
  const double T = 2.0;
  const std::optional<double> e = path_energy(dynamics, unit_move(10.0), cubic(), T, 2);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(*e, 6.0 / (T * T * T), 1e-14);
  // Weights scale it.
  ocp::TimeEnergyProblem weighted = unit_move(10.0);
  weighted.weights = Eigen::VectorXd::Constant(1, 3.0);
  EXPECT_NEAR(*path_energy(dynamics, weighted, cubic(), T), 18.0 / (T * T * T), 1e-12);
}

TEST(PathEnergy, NoneWhereTheControlIsNotAdmissible) {
  testing::DoubleIntegratorDynamics dynamics;
  // |u| peaks at 6 / T^2 = 1.5 at the ends: a bound of 1 does not hold it.
  EXPECT_FALSE(path_energy(dynamics, unit_move(1.0), cubic(), 2.0).has_value());
  // A velocity that is not the position's rate: no control makes it a motion.
  EXPECT_FALSE(path_energy(dynamics, unit_move(10.0), cubic(1e-3), 2.0).has_value());
  // A path to another target.
  ocp::TimeEnergyProblem elsewhere = unit_move(10.0);
  elsewhere.final_state[0] = 2.0;
  EXPECT_FALSE(path_energy(dynamics, elsewhere, cubic(), 2.0).has_value());
  // ... unless that end is free.
  elsewhere.final_free = {true, false};
  EXPECT_TRUE(path_energy(dynamics, elsewhere, cubic(), 2.0).has_value());
  EXPECT_THROW(path_energy(dynamics, unit_move(10.0), cubic(), 2.0, 3), InvalidArgument);
  EXPECT_THROW(path_energy(dynamics, unit_move(10.0), cubic(), 0.0), InvalidArgument);
  EXPECT_THROW(path_energy(dynamics, unit_move(10.0), StatePath{}, 2.0), InvalidArgument);
}

}  // namespace
}  // namespace mintime::indirect
