#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "mintime/control/bang_bang_then_pd.hpp"
#include "mintime/control/closed_loop.hpp"
#include "mintime/control/double_line_pd.hpp"
#include "mintime/control/response_summary.hpp"
#include "mintime/control/time_optimal_pd.hpp"
#include "mintime/core/error.hpp"
#include "mintime/ocp/rigid_time_optimal.hpp"

namespace mintime::control {
namespace {

const models::FlexibleArmData kPaperArm{0.151, 211.5, 92.9, 15.0};
constexpr double kY0 = std::numbers::pi / 10;

SimulationOptions options(double duration, double period = 0.0) {
  SimulationOptions o;
  o.duration = duration;
  o.sampling_period = period;
  return o;
}

// Zero-order hold on a linear plant has an exact discretisation: x+ = e^(AT) x + Gamma u with
// Gamma = int_0^T e^(As) ds B (from the exponential of the augmented matrix [A B; 0 0]).
TEST(ClosedLoop, SampledDataMatchesExactZohDiscretisation) {
  const models::DoubleIntegrator servo{1.0, 5.0};
  const auto plant = servo.state_space();
  const double T = 0.01, k = 40.0, rho = 3.0;
  SaturatedPd law({k, rho}, 5.0);
  const auto result = simulate(plant, law, Eigen::Vector2d(10.0, 0.0), options(3.0, T));
  ASSERT_EQ(result.status, Status::success);

  Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
  augmented.topLeftCorner(2, 2) = plant.A();
  augmented.topRightCorner(2, 1) = plant.B();
  const Eigen::Matrix3d E = (augmented * T).exp();
  Eigen::Vector2d x(10.0, 0.0);
  for (int step = 0; step < 300; ++step) {
    const double u = law.value(x[0], x[1]);
    x = E.topLeftCorner(2, 2) * x + E.topRightCorner(2, 1) * u;
    const double t = (step + 1) * T;
    if (step % 37 == 0 || step == 299) {
      const Eigen::VectorXd got = result.trajectory.state(std::min(t, 3.0));
      EXPECT_LT((got - x).norm(), 1e-8) << "t = " << t;
    }
  }
  // Within a sample the control is held.
  EXPECT_EQ(result.trajectory.control(0.0151)[0], result.trajectory.control(0.0199)[0]);
}

TEST(ClosedLoop, HighGainTimeOptimalPdFollowsBangBang) {
  const models::DoubleIntegrator servo{1.0, 5.0};
  const auto plant = servo.state_space();
  const Eigen::Vector2d x0(10.0, 0.0);
  const auto optimal = ocp::rigid_rest_to_rest(servo, 10.0);
  BangBangThenPd bang_bang(optimal.schedule);
  SaturatedPd pd = rigid_time_optimal_pd(servo, 10.0, 300.0);
  const auto a = simulate(plant, bang_bang, x0, options(4.0));
  const auto b = simulate(plant, pd, x0, options(4.0));
  // Open loop reaches the origin at rest at t_f exactly.
  EXPECT_LT(a.trajectory.state(optimal.travel_time).norm(), 1e-7);
  for (double t = 0.0; t < 0.9 * optimal.travel_time; t += 0.05)
    EXPECT_NEAR(a.trajectory.state(t)[0], b.trajectory.state(t)[0], 0.02) << t;
  EXPECT_EQ(a.mode_switches, 2);  // one switch, then the end of the schedule
}

TEST(ClosedLoop, DoubleLinePdSwitchesExactlyAtHalfTheMove) {
  const auto arm = models::FlexibleArm::from_data(kPaperArm);
  const auto plant = arm.state_space();
  const auto design = design_flexible_pd(arm, kY0);
  DoubleLinePd law(125.0, design.rho1, design.rho2, design.bang_bang.switching_points[1], kY0,
                   15.0);
  const auto result = simulate(plant, law, arm.rest_state(kY0), options(0.3));
  ASSERT_EQ(result.mode_switches, 1);
  const Trajectory& tr = result.trajectory;
  std::size_t jump = 0;
  for (std::size_t i = 1; i < tr.size(); ++i)
    if (tr.time(i) == tr.time(i - 1)) jump = i;
  ASSERT_GT(jump, 0u);
  Eigen::VectorXd y(2);
  plant.output(tr.state_at(jump), y);
  EXPECT_NEAR(y[0], kY0 / 2, 1e-10);
  EXPECT_TRUE(law.in_second_half());
}

// A move in the other direction is the mirror image.
TEST(ClosedLoop, NegativeMoveMirrorsThePositiveOne) {
  const auto arm = models::FlexibleArm::from_data(kPaperArm);
  const auto plant = arm.state_space();
  const auto up = design_flexible_pd(arm, kY0);
  const auto down = design_flexible_pd(arm, -kY0);
  DoubleLinePd law_up(125.0, up.rho1, up.rho2, up.bang_bang.switching_points[1], kY0, 15.0);
  DoubleLinePd law_down(125.0, down.rho1, down.rho2, down.bang_bang.switching_points[1], -kY0,
                        15.0);
  const auto a = simulate(plant, law_up, arm.rest_state(kY0), options(0.3));
  const auto b = simulate(plant, law_down, arm.rest_state(-kY0), options(0.3));
  for (double t = 0.0; t < 0.3; t += 0.01)
    EXPECT_NEAR(a.trajectory.state(t)[0], -b.trajectory.state(t)[0], 1e-8);
  EXPECT_NEAR(summarize_response(a, plant, 0.0, 0.02).settling_time,
              summarize_response(b, plant, 0.0, 0.02).settling_time, 1e-9);
}

// The open-loop schedule is exact only for the model it was computed for.
TEST(ClosedLoop, ModelErrorSpoilsTheOpenLoopMove) {
  const auto nominal = models::FlexibleArm::from_data(kPaperArm);
  auto actual = nominal;
  actual.b0 *= 1.05;
  const auto schedule = design_flexible_pd(nominal, kY0).bang_bang;
  BangBangThenPd law(schedule.schedule);
  const double tf = schedule.travel_time;
  const auto exact = simulate(nominal.state_space(), law, nominal.rest_state(kY0), options(tf));
  const auto wrong = simulate(actual.state_space(), law, actual.rest_state(kY0), options(tf));
  Eigen::VectorXd y(2);
  nominal.state_space().output(exact.trajectory.state(tf), y);
  EXPECT_LT(std::abs(y[0]), 1e-8);
  actual.state_space().output(wrong.trajectory.state(tf), y);
  EXPECT_GT(std::abs(y[0]), 1e-3);
}

TEST(ClosedLoop, BangBangThenPdHandsOverAtTheGivenTime) {
  const auto arm = models::FlexibleArm::from_data(kPaperArm);
  const auto bb = design_flexible_pd(arm, kY0).bang_bang;
  const double handover = 0.9 * bb.travel_time;
  BangBangThenPd law(bb.schedule, handover, SaturatedPd({38.4, 134.5}, 15.0));
  const auto result = simulate(arm.state_space(), law, arm.rest_state(kY0), options(0.3));
  const Trajectory& tr = result.trajectory;
  // Before the handover the schedule's level (+15 on the last interval), after it PD.
  EXPECT_EQ(tr.control(handover - 1e-6)[0], 15.0);
  Eigen::VectorXd y(2);
  arm.state_space().output(tr.state(handover), y);
  EXPECT_NEAR(tr.control(handover)[0], SaturatedPd({38.4, 134.5}, 15.0).value(y[0], y[1]), 1e-9);
  EXPECT_EQ(result.mode_switches, 4);  // three switches, then the handover
}

TEST(ClosedLoop, RejectsMisuse) {
  const auto plant = models::DoubleIntegrator{1.0, 5.0}.state_space();
  SaturatedPd law({10.0, 1.0}, 5.0);
  EXPECT_THROW(simulate(plant, law, Eigen::Vector3d(1, 0, 0), options(1.0)), InvalidArgument);
  EXPECT_THROW(simulate(plant, law, Eigen::Vector2d(1, 0), options(-1.0)), InvalidArgument);
  EXPECT_THROW(simulate(plant, law, Eigen::Vector2d(1, 0), options(1.0, -0.1)), InvalidArgument);
  EXPECT_THROW(simulate(plant, law, Eigen::Vector2d(1, 0), options(1.0, 2.0)), InvalidArgument);
  EXPECT_THROW(simulate(plant, law, Eigen::Vector2d(std::nan(""), 0), options(1.0)),
               InvalidArgument);
  // A PD law reads angle and rate: a plant that measures the angle only is refused.
  const models::LinearSystem angle_only(plant.A(), plant.B(), Eigen::MatrixXd{{1.0, 0.0}});
  EXPECT_THROW(simulate(angle_only, law, Eigen::Vector2d(1, 0), options(1.0)), InvalidArgument);
  SimulationOptions bad = options(1.0);
  bad.integrator.absolute_tolerance = -1.0;
  EXPECT_THROW(simulate(plant, law, Eigen::Vector2d(1, 0), bad), InvalidArgument);
}

}  // namespace
}  // namespace mintime::control
