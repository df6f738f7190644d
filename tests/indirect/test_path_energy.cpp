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

TEST(PathEnergy, NoneWhereTheControlIsNotAdmissibleOrThePathNoMotion) {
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
  // A path from another start, unless that start is free.
  ocp::TimeEnergyProblem from_elsewhere = unit_move(10.0);
  from_elsewhere.initial_state[0] = -1.0;
  EXPECT_FALSE(path_energy(dynamics, from_elsewhere, cubic(), 2.0).has_value());
  from_elsewhere.initial_free = {true, false};
  EXPECT_TRUE(path_energy(dynamics, from_elsewhere, cubic(), 2.0).has_value());
  // Positions that move while the path reports no velocity and no rates: u = 0 fits the rates
  // it gives, but they are not the states' rates.
  const StatePath frozen = [](double s, double, Eigen::VectorXd& x, Eigen::VectorXd& rate) {
    x = Eigen::Vector2d(3 * s * s - 2 * s * s * s, 0.0);
    rate = Eigen::Vector2d::Zero();
  };
  EXPECT_FALSE(path_energy(dynamics, unit_move(10.0), frozen, 2.0).has_value());
  EXPECT_THROW(path_energy(dynamics, unit_move(10.0), cubic(), 2.0, 3), InvalidArgument);
  EXPECT_THROW(path_energy(dynamics, unit_move(10.0), cubic(), 0.0), InvalidArgument);
  EXPECT_THROW(path_energy(dynamics, unit_move(10.0), StatePath{}, 2.0), InvalidArgument);
}

// Beyond the numerical error only: max(1e-3, 100 tolerance) of the reference.
TEST(PathEnergy, DearerOnlyBeyondTheNumericalError) {
  EXPECT_FALSE(dearer_than_path(1.0009, 1.0, 1e-6));
  EXPECT_TRUE(dearer_than_path(1.0011, 1.0, 1e-6));
  EXPECT_FALSE(dearer_than_path(1.009, 1.0, 1e-4));
  EXPECT_TRUE(dearer_than_path(1.011, 1.0, 1e-4));
  EXPECT_FALSE(dearer_than_path(0.5, 1.0, 1e-6));
}

}  // namespace
}  // namespace mintime::indirect
