#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mintime/core/error.hpp"
#include "mintime/ocp/flexible_time_optimal.hpp"
#include "mintime/ocp/rigid_time_optimal.hpp"
#include "mintime/ode/dense_integrator.hpp"

namespace mintime::ocp {
namespace {

const models::FlexibleArmData kPaperArm{0.151, 211.5, 92.9, 15.0};

/// Integrates dx/dt = A x + B u(t) under the schedule, restarting at every switch; returns the
/// state at each switching instant (index i: after interval i).
std::vector<Eigen::VectorXd> integrate_schedule(const models::LinearSystem& plant,
                                                const BangBangSchedule& schedule,
                                                Eigen::VectorXd x) {
  double u = 0.0;
  ode::IntegratorOptions options;
  options.absolute_tolerance = options.relative_tolerance = 1e-12;
  ode::DenseIntegrator integrator(
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& xs, Eigen::Ref<Eigen::VectorXd> dx) {
        plant.dynamics(t, xs, Eigen::VectorXd::Constant(1, u), dx);
      },
      plant.state_dim(), options);
  std::vector<Eigen::VectorXd> states;
  for (std::size_t i = 0; i + 1 < schedule.times.size(); ++i) {
    u = schedule.levels[i];
    integrator.initialize(schedule.times[i], x);
    integrator.run(schedule.times[i + 1]);
    x = integrator.state();
    states.push_back(x);
  }
  return states;
}

TEST(RigidRestToRest, TravelTimeClosedFormAgreesWithSimulation) {
  const models::DoubleIntegrator servo{1.0, 5.0};
  for (double x0 : {10.0, -3.0, 0.02}) {
    const RigidRestToRest r = rigid_rest_to_rest(servo, x0);
    EXPECT_DOUBLE_EQ(r.travel_time, 2.0 * std::sqrt(std::abs(x0) / 5.0));
    const auto states = integrate_schedule(servo.state_space(), r.schedule, Eigen::Vector2d(x0, 0));
    EXPECT_NEAR(states[0][0], r.switching_position, 1e-9 * std::abs(x0));
    EXPECT_NEAR(states[0][1], r.switching_velocity, 1e-9 * std::abs(x0));
    EXPECT_LT(states.back().norm(), 1e-9 * std::abs(x0));  // at rest at the origin
  }
}

TEST(FlexibleRestToRest, SolvesEqs9And10) {
  const auto arm = models::FlexibleArm::from_data(kPaperArm);
  const FlexibleRestToRest r = flexible_rest_to_rest(arm, std::numbers::pi / 10);
  EXPECT_LT(std::abs(r.residual_eq9), 1e-15);
  EXPECT_LT(std::abs(r.residual_eq10), 1e-12);
  // Independent evaluation of the two equations.
  const double tf = r.travel_time, ta = r.t_a, w = arm.omega;
  EXPECT_NEAR(std::pow(tf / 2, 2) - 2 * ta * ta, (std::numbers::pi / 10) / (arm.b0 * arm.b0 * 15.0),
              1e-15);
  EXPECT_NEAR(std::cos(w * tf / 2) - 2 * std::cos(w * ta) + 1, 0.0, 1e-12);
}

// The meant root is the shortest move: no t_a in (0, t_a*) solves eq 10 (checked on a grid ten
// times finer than the solver's own scan).
TEST(FlexibleRestToRest, PicksTheShortestMove) {
  const auto arm = models::FlexibleArm::from_data(kPaperArm);
  const double y0 = std::numbers::pi / 10;
  const FlexibleRestToRest r = flexible_rest_to_rest(arm, y0);
  const double rigid = y0 / (arm.b0 * arm.b0 * 15.0);
  const auto eq10 = [&](double ta) {
    return std::cos(arm.omega * std::sqrt(rigid + 2 * ta * ta)) - 2 * std::cos(arm.omega * ta) + 1;
  };
  for (int i = 0; i < 5000; ++i) EXPECT_LT(eq10(r.t_a * i / 5000.0), 0.0) << i;
  EXPECT_GE(r.travel_time, 2.0 * std::sqrt(rigid));  // never faster than the rigid move
}

// Eq 14's switching points and the end state against forward integration of eqs 7-8.
TEST(FlexibleRestToRest, SwitchingPointsMatchForwardPropagation) {
  const auto arm = models::FlexibleArm::from_data(kPaperArm);
  const double y0 = std::numbers::pi / 10;
  const FlexibleRestToRest r = flexible_rest_to_rest(arm, y0);
  const auto plant = arm.state_space();
  const auto states = integrate_schedule(plant, r.schedule, arm.rest_state(y0));
  Eigen::VectorXd y(2);
  for (int i = 0; i < 3; ++i) {
    plant.output(states[i], y);
    EXPECT_NEAR(y[0], r.switching_points[i].y1, 1e-9) << "s" << i + 1;
    EXPECT_NEAR(y[1], r.switching_points[i].y2, 1e-8) << "s" << i + 1;
  }
  EXPECT_LT(states[3].cwiseAbs().maxCoeff(), 1e-8);  // rest at the target, mode quiet
  EXPECT_NEAR(r.switching_points[1].y1, y0 / 2, 1e-12);
}

// Rest-to-rest must hold for arms and moves the paper never tried (fixed, printed seed).
TEST(FlexibleRestToRest, RestToRestOnRandomArms) {
  const unsigned seed = 20001;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> J(0.01, 2.0), P(5.0, 400.0), ratio(1.05, 4.0),
      M(0.5, 50.0), y0(-1.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const double pole = P(rng);
    const auto arm = models::FlexibleArm::from_data({J(rng), pole, pole / ratio(rng), M(rng)});
    double move = y0(rng);
    if (std::abs(move) < 1e-3) move = 0.5;
    const FlexibleRestToRest r = flexible_rest_to_rest(arm, move);
    EXPECT_LT(std::abs(r.residual_eq10), 1e-9) << "seed " << seed << " trial " << trial;
    Eigen::Vector4d x = arm.rest_state(move);
    const auto durations = r.schedule.durations();
    for (std::size_t i = 0; i < durations.size(); ++i)
      x = propagate_modal(arm, x, r.schedule.levels[i], durations[i]);
    const double scale = std::abs(move) / arm.b0;
    EXPECT_LT(std::abs(x[0]), 1e-9 * scale) << "seed " << seed << " trial " << trial;
    EXPECT_LT(std::abs(x[1]) * r.travel_time, 1e-9 * scale) << "trial " << trial;
    EXPECT_LT(std::abs(arm.b1 * x[2]) + std::abs(arm.b1 * x[3] / arm.omega), 1e-8 * std::abs(move))
        << "seed " << seed << " trial " << trial;
  }
}

TEST(TimeOptimal, RejectsMisuse) {
  EXPECT_THROW(rigid_rest_to_rest({1.0, 5.0}, 0.0), InvalidArgument);
  EXPECT_THROW(rigid_rest_to_rest({-1.0, 5.0}, 1.0), InvalidArgument);
  EXPECT_THROW(rigid_rest_to_rest({1.0, 0.0}, 1.0), InvalidArgument);
  const auto arm = models::FlexibleArm::from_data(kPaperArm);
  EXPECT_THROW(flexible_rest_to_rest(arm, 0.0), InvalidArgument);
  EXPECT_THROW(flexible_rest_to_rest(arm, std::nan("")), InvalidArgument);
  models::FlexibleArm broken = arm;
  broken.torque_bound = 0.0;
  EXPECT_THROW(flexible_rest_to_rest(broken, 0.1), InvalidArgument);
}

TEST(BangBangSchedule, ValueIsRightContinuousAndZeroAfterTheEnd) {
  const BangBangSchedule s{{0.0, 1.0, 3.0}, {-2.0, 2.0}};
  EXPECT_EQ(s.value(0.0), -2.0);
  EXPECT_EQ(s.value(1.0), 2.0);
  EXPECT_EQ(s.value(3.0), 0.0);
  EXPECT_EQ(s.durations(), (std::vector<double>{1.0, 2.0}));
  EXPECT_THROW((BangBangSchedule{{0.0, 1.0}, {1.0, 2.0}}.validate()), InvalidArgument);
  EXPECT_THROW((BangBangSchedule{{0.5, 1.0}, {1.0}}.validate()), InvalidArgument);
}

}  // namespace
}  // namespace mintime::ocp
