#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "mintime/core/error.hpp"
#include "mintime/ode/dense_integrator.hpp"

namespace mintime::ode {
namespace {

// A lightly damped rigid + oscillating mode, the shape of the flexible-arm model.
Eigen::Matrix4d test_matrix() {
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0,    //
      0, -0.3, 0, 0,  //
      0, 0, 0, 1,     //
      0, 0, -400.0, -0.8;
  return A;
}

RightHandSide linear(const Eigen::Matrix4d& A) {
  return [A](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dx) {
    dx.noalias() = A * x;
  };
}

TEST(DenseIntegrator, LinearSystemMatchesMatrixExponential) {
  const Eigen::Matrix4d A = test_matrix();
  const Eigen::Vector4d x0(1.0, -2.0, 0.5, 3.0);
  DenseIntegrator integrator(linear(A), 4);
  integrator.initialize(0.0, x0);
  for (double t : {0.1, 0.77, 2.0}) {
    const RunResult run = integrator.run(t);
    ASSERT_EQ(run.status, Status::success);
    const Eigen::Vector4d exact = (A * t).exp() * x0;
    const Eigen::Vector4d got = integrator.state();
    EXPECT_LT((got - exact).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + exact.norm())) << "t = " << t;
    EXPECT_DOUBLE_EQ(integrator.time(), t);
  }
}

TEST(DenseIntegrator, ErrorShrinksWithTolerance) {
  const Eigen::Matrix4d A = test_matrix();
  const Eigen::Vector4d x0(1.0, -2.0, 0.5, 3.0);
  const Eigen::Vector4d exact = (A * 1.5).exp() * x0;
  std::vector<double> errors;
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    IntegratorOptions options;
    options.absolute_tolerance = options.relative_tolerance = tol;
    DenseIntegrator integrator(linear(A), 4, options);
    integrator.initialize(0.0, x0);
    integrator.run(1.5);
    errors.push_back((Eigen::Vector4d(integrator.state()) - exact).norm());
  }
  EXPECT_LT(errors[1], errors[0] / 50.0);
  EXPECT_LT(errors[2], errors[1] / 50.0);
}

TEST(DenseIntegrator, LocatesZeroCrossingToTheEventTolerance) {
  // x = (cos t, -sin t): x1 falls through zero at pi/2, 3pi/2 rises.
  const RightHandSide oscillator = [](double, const Eigen::Ref<const Eigen::VectorXd>& x,
                                      Eigen::Ref<Eigen::VectorXd> dx) {
    dx[0] = x[1];
    dx[1] = -x[0];
  };
  DenseIntegrator integrator(oscillator, 2);
  integrator.initialize(0.0, Eigen::Vector2d(1.0, 0.0));
  const Event rising{[](double, const Eigen::Ref<const Eigen::VectorXd>& x) { return x[0]; },
                     Crossing::rising};
  const RunResult first = integrator.run(10.0, {&rising, 1});
  ASSERT_EQ(first.event, 0);
  EXPECT_NEAR(first.time, 1.5 * std::numbers::pi, 1e-9);  // the falling crossing is skipped

  const Event any{[](double, const Eigen::Ref<const Eigen::VectorXd>& x) { return x[0]; }};
  const RunResult second = integrator.run(10.0, {&any, 1});
  ASSERT_EQ(second.event, 0);
  EXPECT_NEAR(second.time, 2.5 * std::numbers::pi, 1e-9);
}

TEST(DenseIntegrator, TimeEventsAndEarliestOfSeveral) {
  DenseIntegrator integrator(linear(test_matrix()), 4);
  integrator.initialize(0.0, Eigen::Vector4d(1, 0, 0, 0));
  const Event events[] = {
      {[](double t, const Eigen::Ref<const Eigen::VectorXd>&) { return 0.7 - t; }},
      {[](double t, const Eigen::Ref<const Eigen::VectorXd>&) { return 0.3 - t; }},
  };
  const RunResult run = integrator.run(5.0, events);
  EXPECT_EQ(run.event, 1);
  EXPECT_NEAR(run.time, 0.3, 1e-13);
}

TEST(DenseIntegrator, ObserverSeesIncreasingTimesEndingAtTheStop) {
  DenseIntegrator integrator(linear(test_matrix()), 4);
  integrator.initialize(0.0, Eigen::Vector4d(1, 0, 0.1, 0));
  std::vector<double> times;
  integrator.run(1.0, {},
                 [&](double t, const Eigen::Ref<const Eigen::VectorXd>&) { times.push_back(t); });
  ASSERT_GT(times.size(), 10u);
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GT(times[i], times[i - 1]);
  EXPECT_DOUBLE_EQ(times.back(), 1.0);
}

TEST(DenseIntegrator, ReportsStepBudgetAndNonFiniteStates) {
  IntegratorOptions options;
  options.max_steps = 5;
  DenseIntegrator limited(linear(test_matrix()), 4, options);
  limited.initialize(0.0, Eigen::Vector4d(1, 0, 1, 0));
  EXPECT_EQ(limited.run(10.0).status, Status::max_steps);

  const RightHandSide blow_up = [](double, const Eigen::Ref<const Eigen::VectorXd>& x,
                                   Eigen::Ref<Eigen::VectorXd> dx) { dx[0] = x[0] * x[0]; };
  DenseIntegrator exploding(blow_up, 1);
  exploding.initialize(0.0, Eigen::VectorXd::Constant(1, 1.0));  // x = 1/(1-t)
  const RunResult run = exploding.run(2.0);
  EXPECT_NE(run.status, Status::success);
  EXPECT_LT(exploding.time(), 1.0 + 1e-6);
}

TEST(DenseIntegrator, RejectsMisuse) {
  IntegratorOptions bad;
  bad.relative_tolerance = -1e-6;
  EXPECT_THROW(DenseIntegrator(linear(test_matrix()), 4, bad), InvalidArgument);
  DenseIntegrator integrator(linear(test_matrix()), 4);
  EXPECT_THROW(integrator.run(1.0), InvalidArgument);  // not initialised
  EXPECT_THROW(integrator.initialize(0.0, Eigen::Vector3d(1, 2, 3)), InvalidArgument);
  EXPECT_THROW(integrator.initialize(0.0, Eigen::Vector4d(1, std::nan(""), 0, 0)), InvalidArgument);
  integrator.initialize(1.0, Eigen::Vector4d(1, 0, 0, 0));
  EXPECT_THROW(integrator.run(0.5), InvalidArgument);
}

}  // namespace
}  // namespace mintime::ode
