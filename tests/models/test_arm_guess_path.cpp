// quintic_arm_path: meets the end states and is consistent with the state form, in every form.

#include <gtest/gtest.h>

#include "mintime/models/arm_guess_path.hpp"
#include "mintime/models/presets.hpp"

namespace mintime::models {
namespace {

/// x0 and xf of the form with moving end states (velocities and, in the jerk form, accelerations
/// nonzero; in the current form currents that are not the ones inverse dynamics gives).
std::pair<Eigen::VectorXd, Eigen::VectorXd> moving_ends(const ArmDynamics& model) {
  const int n = model.dof(), nx = model.state_dim();
  Eigen::VectorXd x0(nx), xf(nx);
  x0.head(2 * n) << 0.1, -0.2, 0.5, -0.3;
  xf.head(2 * n) << 0.9, 0.7, -0.4, 0.2;
  if (nx > 2 * n) {
    x0.tail(n) << 1.5, -2.0;
    xf.tail(n) << -0.5, 3.0;
  }
  return {x0, xf};
}

TEST(QuinticArmPath, MeetsTheEndsAndItsOwnRates) {
  const MotorDrivenArm arm = pedro_two_link_arm();
  for (const ArmStateForm form : {ArmStateForm::torque, ArmStateForm::voltage_static,
                                  ArmStateForm::voltage_current, ArmStateForm::voltage_jerk}) {
    SCOPED_TRACE(static_cast<int>(form));
    const ArmDynamics model(arm.chain, arm.motors, form);
    const auto [x0, xf] = moving_ends(model);
    const double T = 0.7;
    const GuessPath path = quintic_arm_path(model, x0, xf);
    Eigen::VectorXd x, rate, ahead, behind, unused;
    path(0.0, T, x, rate);
    EXPECT_LT((x - x0).cwiseAbs().maxCoeff(), 1e-12);
    path(1.0, T, x, rate);
    EXPECT_LT((x - xf).cwiseAbs().maxCoeff(), 1e-12);
    // rate = dx/dt = (dx/ds) / T, by central differences in s.
    for (const double s : {0.2, 0.5, 0.85}) {
      const double h = 1e-5;
      path(s, T, x, rate);
      path(s + h, T, ahead, unused);
      path(s - h, T, behind, unused);
      const Eigen::VectorXd differences = (ahead - behind) / (2.0 * h * T);
      EXPECT_LT((rate - differences).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + rate.norm())) << s;
      // The positions' rates are the velocities.
      EXPECT_LT((rate.head(2) - x.segment(2, 2)).cwiseAbs().maxCoeff(), 1e-12) << s;
    }
  }
}

TEST(QuinticArmPath, RejectsWrongSizesAndTimes) {
  const MotorDrivenArm arm = pedro_two_link_arm();
  const ArmDynamics model(arm.chain, arm.motors, ArmStateForm::voltage_current);
  EXPECT_THROW(quintic_arm_path(model, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(6)),
               InvalidArgument);
  const GuessPath path =
      quintic_arm_path(model, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Ones(6));
  Eigen::VectorXd x, rate;
  EXPECT_THROW(path(0.5, 0.0, x, rate), InvalidArgument);
}

}  // namespace
}  // namespace mintime::models
