#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <complex>
#include <numbers>

#include "mintime/core/error.hpp"
#include "mintime/models/double_integrator.hpp"
#include "mintime/models/flexible_arm.hpp"

namespace mintime::models {
namespace {

const FlexibleArmData kPaperArm{0.151, 211.5, 92.9, 15.0};

// Transfer function from u to y1 of a LinearSystem at s, straight from (A, B, C).
std::complex<double> transfer(const LinearSystem& system, std::complex<double> s) {
  const long n = system.A().rows();
  const Eigen::MatrixXcd sI_A =
      s * Eigen::MatrixXcd::Identity(n, n) - system.A().cast<std::complex<double>>();
  const Eigen::VectorXcd x = sI_A.lu().solve(system.B().cast<std::complex<double>>().col(0));
  return (system.C().cast<std::complex<double>>().row(0) * x)(0);
}

TEST(FlexibleArm, Eq16FromPhysicalData) {
  const FlexibleArm arm = FlexibleArm::from_data(kPaperArm);
  EXPECT_NEAR(arm.b0, 1.0 / std::sqrt(0.151), 1e-14);
  EXPECT_NEAR(arm.b1 * arm.b1 / (arm.b0 * arm.b0), 211.5 * 211.5 / (92.9 * 92.9) - 1.0, 1e-12);
  EXPECT_NEAR(arm.omega, 2.0 * std::numbers::pi * 211.5, 1e-9);
}

// Independent check of eq 16: the joint-angle transfer function b0^2/s^2 + b1^2/(s^2 + w^2) must
// have its pole at P Hz and its zero at Z Hz when the frequencies are read as Hz.
TEST(FlexibleArm, PoleAndZeroSitAtTheGivenFrequencies) {
  const LinearSystem system = FlexibleArm::from_data(kPaperArm).state_space();
  const double two_pi = 2.0 * std::numbers::pi;
  const std::complex<double> at_zero{0.0, two_pi * 92.9};
  EXPECT_LT(std::abs(transfer(system, at_zero)), 1e-10);
  const std::complex<double> near_pole{0.0, two_pi * 211.5 * (1.0 + 1e-9)};
  const std::complex<double> away{0.0, two_pi * 211.5 * 1.5};
  EXPECT_GT(std::abs(transfer(system, near_pole)), 1e6 * std::abs(transfer(system, away)));
  // Low frequencies: rigid body of inertia J.
  const std::complex<double> slow{0.0, 1e-3};
  EXPECT_NEAR(std::abs(transfer(system, slow) * slow * slow), 1.0 / 0.151, 1e-6);
}

TEST(FlexibleArm, RestStateGivesTheOutputAngle) {
  const FlexibleArm arm = FlexibleArm::from_data(kPaperArm);
  const LinearSystem system = arm.state_space();
  Eigen::VectorXd y(2);
  system.output(arm.rest_state(0.3), y);
  EXPECT_NEAR(y[0], 0.3, 1e-15);
  EXPECT_EQ(y[1], 0.0);
}

TEST(FlexibleArm, RejectsNonPhysicalData) {
  auto with = [](auto change) {
    FlexibleArmData d = kPaperArm;
    change(d);
    return d;
  };
  EXPECT_THROW(FlexibleArm::from_data(with([](auto& d) { d.inertia = 0.0; })), InvalidArgument);
  EXPECT_THROW(FlexibleArm::from_data(with([](auto& d) { d.torque_bound = -1.0; })),
               InvalidArgument);
  EXPECT_THROW(FlexibleArm::from_data(with([](auto& d) { d.first_zero = d.first_pole; })),
               InvalidArgument);
  EXPECT_THROW(FlexibleArm::from_data(with([](auto& d) { d.first_zero = 300.0; })),
               InvalidArgument);
  EXPECT_THROW(FlexibleArm::from_data(with([](auto& d) { d.first_pole = std::nan(""); })),
               InvalidArgument);
  try {
    FlexibleArm::from_data(with([](auto& d) { d.first_zero = 300.0; }));
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("first_zero (Z) < first_pole (P)"), std::string::npos);
  }
}

TEST(DoubleIntegrator, StateSpaceAndValidation) {
  const LinearSystem system = DoubleIntegrator{2.0, 5.0}.state_space();
  Eigen::VectorXd dx(2);
  system.dynamics(0.0, Eigen::Vector2d(1.0, 3.0), Eigen::VectorXd::Constant(1, 4.0), dx);
  EXPECT_EQ(dx, Eigen::Vector2d(3.0, 8.0));
  EXPECT_THROW((DoubleIntegrator{0.0, 5.0}.state_space()), InvalidArgument);
  EXPECT_THROW((DoubleIntegrator{1.0, -5.0}.state_space()), InvalidArgument);
}

TEST(LinearSystem, RejectsInconsistentSizes) {
  EXPECT_THROW(LinearSystem(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(2, 1),
                            Eigen::MatrixXd::Zero(1, 2)),
               InvalidArgument);
  EXPECT_THROW(LinearSystem(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(3, 1),
                            Eigen::MatrixXd::Zero(1, 2)),
               InvalidArgument);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 2);
  A(0, 0) = std::nan("");
  EXPECT_THROW(LinearSystem(A, Eigen::MatrixXd::Zero(2, 1), Eigen::MatrixXd::Zero(1, 2)),
               InvalidArgument);
}

}  // namespace
}  // namespace mintime::models
