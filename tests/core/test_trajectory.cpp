#include <gtest/gtest.h>

#include <cmath>

#include "mintime/core/error.hpp"
#include "mintime/core/status.hpp"
#include "mintime/core/trajectory.hpp"

namespace mintime {
namespace {

// x(t) = (sin t, cos t): the cubic Hermite dense output is fourth-order accurate.
Trajectory sampled_circle(double step) {
  Trajectory trajectory(2, 1);
  for (double t = 0.0; t <= 2.0 + 1e-12; t += step) {
    const Eigen::Vector2d x(std::sin(t), std::cos(t)), dx(std::cos(t), -std::sin(t));
    trajectory.append(t, x, dx, Eigen::VectorXd::Constant(1, t));
  }
  return trajectory;
}

double max_error(const Trajectory& trajectory) {
  double worst = 0.0;
  for (double t = 0.0; t <= trajectory.final_time(); t += 0.0123)
    worst = std::max(worst, std::abs(trajectory.state(t)[0] - std::sin(t)));
  return worst;
}

TEST(Trajectory, HermiteDenseOutputIsFourthOrder) {
  const double coarse = max_error(sampled_circle(0.1));
  const double fine = max_error(sampled_circle(0.05));
  EXPECT_LT(coarse, 1e-5);
  EXPECT_NEAR(std::log2(coarse / fine), 4.0, 0.5);
}

TEST(Trajectory, ControlIsLinearAndJumpsAreRightContinuous) {
  Trajectory trajectory(1, 1);
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  trajectory.append(0.0, x, x, Eigen::VectorXd::Constant(1, 0.0));
  trajectory.append(1.0, x, x, Eigen::VectorXd::Constant(1, 2.0));
  trajectory.append(1.0, x, x, Eigen::VectorXd::Constant(1, -5.0));
  trajectory.append(2.0, x, x, Eigen::VectorXd::Constant(1, -5.0));
  EXPECT_DOUBLE_EQ(trajectory.control(0.5)[0], 1.0);
  EXPECT_DOUBLE_EQ(trajectory.control(1.0)[0], -5.0);
  EXPECT_DOUBLE_EQ(trajectory.control(2.0)[0], -5.0);
}

TEST(Trajectory, RejectsMisuse) {
  Trajectory trajectory(2, 1);
  EXPECT_THROW(trajectory.state(0.0), InvalidArgument);
  const Eigen::Vector2d x(0, 0);
  EXPECT_THROW(trajectory.append(0.0, Eigen::VectorXd::Zero(3), x, Eigen::VectorXd::Zero(1)),
               InvalidArgument);
  trajectory.append(1.0, x, x, Eigen::VectorXd::Zero(1));
  EXPECT_THROW(trajectory.append(0.5, x, x, Eigen::VectorXd::Zero(1)), InvalidArgument);
  EXPECT_THROW(trajectory.append(std::nan(""), x, x, Eigen::VectorXd::Zero(1)), InvalidArgument);
  EXPECT_THROW(trajectory.state(2.0), InvalidArgument);
  try {
    trajectory.append(2.0, Eigen::VectorXd::Zero(3), x, Eigen::VectorXd::Zero(1));
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("expected size 2, got 3"), std::string::npos);
  }
}

TEST(Status, NamesAndExitCodesAreDistinct) {
  EXPECT_EQ(to_string(Status::success), "success");
  EXPECT_EQ(to_string(Status::not_settled), "not_settled");
  EXPECT_EQ(exit_code(Status::success), 0);
  EXPECT_NE(exit_code(Status::not_settled), exit_code(Status::max_steps));
  EXPECT_NE(exit_code(Status::not_settled), 0);
}

TEST(Check, MessagesNameTheFieldAndTheValue) {
  try {
    check::positive("FlexibleArmData.inertia", -2.0);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("FlexibleArmData.inertia"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("-2"), std::string::npos);
  }
  EXPECT_THROW(check::ordered("bounds", 1.0, 1.0), InvalidArgument);
  EXPECT_THROW(check::finite("x", std::nan("")), InvalidArgument);
  EXPECT_NO_THROW(check::ordered("bounds", -1.0, 1.0));
}

}  // namespace
}  // namespace mintime
