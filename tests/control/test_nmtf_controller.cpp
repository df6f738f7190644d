// The NMTF controller: its model quantities against direct rigid-body computations, its closed
// loop on a joint that is exactly q'' = alpha u against the law's own plan, the joint
// synchronisation, bad input, and no allocation in the update.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>

#include "mintime/control/nmtf_controller.hpp"
#include "mintime/control/nmtf_simulation.hpp"
#include "mintime/core/error.hpp"
#include "mintime/models/presets.hpp"

// Counts every allocation made through operator new in this test binary.
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace mintime::control {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::VectorXd degrees(double a, double b, double c) {
  return Eigen::Vector3d(a * kDeg, b * kDeg, c * kDeg);
}
Eigen::VectorXd puma_upper() {
  return Eigen::Vector3d(300.0, 400.0, 200.0);
}

/// One joint about a vertical axis carrying a horizontal rod: gravity exerts no torque, so the
/// joint is exactly q'' = u / I with constant I.
models::SerialChain turntable(double inertia) {
  models::JointSpec joint;
  joint.name = "turntable";
  models::BodySpec body;
  body.name = "rod";
  // A rod of mass m and length l along x about its end: I = m l^2 / 3.
  const double mass = 3.0, length = std::sqrt(3.0 * inertia / mass);
  body.inertia = models::RigidBodyInertia::rod(mass, length, Eigen::Vector3d::UnitX());
  return models::make_serial_chain({joint}, {body});
}

TEST(NmtfController, AveragedParametersMatchForwardDynamics) {
  const models::SerialChain chain = models::puma600_three_joints(2.25);
  const Eigen::VectorXd target = degrees(0.0, -60.0, 210.0);
  for (const double eta : {1.0, 0.5, 0.0}) {
    NmtfSettings settings;
    settings.eta = eta;
    settings.synchronise = false;
    NmtfController controller(chain, -puma_upper(), puma_upper(), target, settings);
    const Eigen::VectorXd q = degrees(30.0, -45.0, 170.0), dq = Eigen::Vector3d(1.0, -2.0, 0.5);
    const Eigen::VectorXd u_previous = Eigen::Vector3d(120.0, -250.0, 80.0);
    controller.reset(u_previous);
    Eigen::VectorXd u(3);
    controller.update(q, dq, u);
    // Independent: alpha_i from the inverse of the mass matrix, beta_i = ddq_i(u_prev) - alpha_i
    // u_prev_i from forward dynamics; at the target alpha_f and beta_f = -alpha_f g_i(q_f).
    models::SerialChainData<double> data(chain);
    const Eigen::MatrixXd inverse = models::mass_matrix(chain, data, q).inverse();
    const Eigen::VectorXd ddq = models::forward_dynamics(chain, data, q, dq, u_previous);
    const Eigen::MatrixXd inverse_f = models::mass_matrix(chain, data, target).inverse();
    const Eigen::VectorXd g_f = models::gravity_torques(chain, data, target);
    for (int i = 0; i < 3; ++i) {
      const double alpha = inverse(i, i), beta = ddq[i] - alpha * u_previous[i];
      const double alpha_f = inverse_f(i, i), beta_f = -alpha_f * g_f[i];
      EXPECT_NEAR(controller.target_alpha()[i], alpha_f, 1e-12 * alpha_f);
      EXPECT_NEAR(controller.target_beta()[i], beta_f, 1e-10 * (1.0 + std::abs(beta_f)));
      EXPECT_NEAR(controller.joint(i).alpha, eta * alpha + (1 - eta) * alpha_f, 1e-12);
      EXPECT_NEAR(controller.joint(i).beta, eta * beta + (1 - eta) * beta_f,
                  1e-9 * (1.0 + std::abs(beta)));
      // The input is the switching law's at the averaged model.
      const TimeFuelSwitchingLaw law({controller.joint(i).alpha, controller.joint(i).beta,
                                      -puma_upper()[i], puma_upper()[i], settings.lambda});
      EXPECT_EQ(u[i], law.control(q[i] - target[i], dq[i]));
    }
  }
}

TEST(NmtfController, ClosedLoopOnAnExactDoubleIntegratorFollowsThePlan) {
  // On q'' = u / I the averaged model is exact, so the sampled loop must reproduce the
  // continuous optimum up to the sampling: arrival and fuel of the plan from the initial state.
  const double inertia = 0.8, bound = 20.0, lambda = 5.0;
  const models::SerialChain chain = turntable(inertia);
  NmtfSettings settings;
  settings.lambda = lambda;
  NmtfController controller(chain, Eigen::VectorXd::Constant(1, -bound),
                            Eigen::VectorXd::Constant(1, bound), Eigen::VectorXd::Constant(1, 1.0),
                            settings);
  const TimeFuelSwitchingLaw law({1.0 / inertia, 0.0, -bound, bound, lambda});
  const TimeFuelPlan plan = law.plan(-1.0, 0.0);
  ASSERT_EQ(plan.count, 3);  // accelerate, coast, brake
  double plan_fuel = 0.0;
  for (int k = 0; k < plan.count; ++k)
    plan_fuel += std::abs(plan.arcs[k].u) * plan.arcs[k].duration;

  NmtfSimulationOptions options;
  options.sampling_period = 1e-4;
  options.duration = plan.time + 0.05;
  options.band = 0.001;
  const NmtfRun run = simulate_nmtf(chain, controller, Eigen::VectorXd::Zero(1), options);
  ASSERT_EQ(run.loop.status, Status::success);
  // It enters the band on the final braking arc, sqrt(2 band / (u+ / I)) before the plan's end.
  const double entry = plan.time - std::sqrt(2.0 * options.band / (bound / inertia));
  EXPECT_NEAR(run.joint_arrival_time[0], entry, 1e-3) << "plan " << plan.time;
  EXPECT_LT(run.overshoot_percent[0], 0.5);
  // The fuel up to the plan's arrival: the ideal's, within the effect of late switches.
  double fuel = 0.0;
  const Trajectory& tr = run.loop.trajectory;
  for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
    const double t1 = std::min(tr.time(k + 1), plan.time);
    if (t1 > tr.time(k)) fuel += std::abs(tr.control_at(k)[0]) * (t1 - tr.time(k));
  }
  EXPECT_NEAR(fuel, plan_fuel, 0.01 * plan_fuel);
}

TEST(NmtfController, SynchronisationEqualisesPredictedArrivals) {
  // Case II of the paper. Gravity helps joints 2 and 3 there, which makes their arrival independent
  // of lambda (case B): only the bound scaling can slow them down, so allow plenty of it.
  const models::SerialChain chain = models::puma600_three_joints();
  const Eigen::VectorXd q0 = degrees(45.0, -30.0, 150.0), target = degrees(0.0, -60.0, 210.0);
  NmtfSettings settings;
  settings.min_bound_scale = 0.05;
  NmtfController controller(chain, -puma_upper(), puma_upper(), target, settings);
  controller.reset(controller.gravity(q0));
  Eigen::VectorXd u(3);
  controller.update(q0, Eigen::VectorXd::Zero(3), u);
  double slowest = 0.0;
  int at_lambda = 0;
  for (int i = 0; i < 3; ++i) {
    slowest = std::max(slowest, controller.joint(i).arrival_time);
    if (controller.joint(i).lambda == controller.settings().lambda) ++at_lambda;
  }
  EXPECT_GE(at_lambda, 1);  // the slowest joint keeps the nominal weight
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(controller.joint(i).arrival_time, slowest, 2e-3 * slowest) << "joint " << i;
    EXPECT_LE(controller.joint(i).lambda, controller.settings().lambda);
  }
}

TEST(NmtfController, SynchronisedJointsArriveCloserTogether) {
  const models::SerialChain chain = models::puma600_three_joints();
  const Eigen::VectorXd q0 = degrees(45.0, -30.0, 150.0), target = degrees(0.0, -60.0, 210.0);
  double spread[2];
  for (const bool sync : {false, true}) {
    NmtfSettings settings;
    settings.synchronise = sync;
    NmtfController controller(chain, -puma_upper(), puma_upper(), target, settings);
    NmtfSimulationOptions options;
    options.duration = 0.6;
    const NmtfRun run = simulate_nmtf(chain, controller, q0, options);
    ASSERT_TRUE(run.settled());
    spread[sync] = run.joint_arrival_time.maxCoeff() - run.joint_arrival_time.minCoeff();
  }
  EXPECT_LT(spread[1], 0.5 * spread[0]) << "without " << spread[0] << " s, with " << spread[1];
}

TEST(NmtfController, PlantMayDifferFromTheControllersModel) {
  // The 2.25 kg payload is in the plant only: the controller's model is wrong, the loop must
  // still settle, and the plant really is the other model (the response differs).
  const models::SerialChain model = models::puma600_three_joints(0.0);
  const models::SerialChain loaded = models::puma600_three_joints(2.25);
  const Eigen::VectorXd q0 = degrees(45.0, -30.0, 150.0), target = degrees(0.0, -60.0, 210.0);
  NmtfSettings settings;
  settings.hold_position = 1e-3;
  settings.hold_velocity = 0.2;
  NmtfSimulationOptions options;
  options.duration = 0.8;
  NmtfController a(model, -puma_upper(), puma_upper(), target, settings);
  NmtfController b(model, -puma_upper(), puma_upper(), target, settings);
  const NmtfRun exact = simulate_nmtf(model, a, q0, options);
  const NmtfRun wrong = simulate_nmtf(loaded, b, q0, options);
  ASSERT_TRUE(exact.settled());
  ASSERT_TRUE(wrong.settled());
  EXPECT_GT(std::abs(wrong.settling_time - exact.settling_time) +
                (wrong.overshoot_percent - exact.overshoot_percent).cwiseAbs().sum(),
            1e-3);
}

TEST(NmtfController, UpdateDoesNotAllocate) {
  const models::SerialChain chain = models::puma600_three_joints();
  NmtfController controller(chain, -puma_upper(), puma_upper(), degrees(0.0, -60.0, 210.0));
  const Eigen::VectorXd q = degrees(45.0, -30.0, 150.0), dq = Eigen::Vector3d(0.3, -0.2, 1.0);
  Eigen::VectorXd u(3);
  controller.reset(controller.gravity(q));
  controller.update(q, dq, u);
  const long before = g_allocations.load();
  for (int k = 0; k < 100; ++k) controller.update(q, dq, u);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NmtfController, RejectsBadInput) {
  const models::SerialChain chain = models::puma600_three_joints();
  const Eigen::VectorXd target = degrees(0.0, -60.0, 210.0);
  const auto expect_message = [](const auto& make, const std::string& text) {
    try {
      make();
      ADD_FAILURE() << "no exception, expected one naming " << text;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  // Joint 2 needs about 130 N m to hold the arm horizontal-ish at the target.
  expect_message(
      [&] {
        NmtfController(chain, -Eigen::Vector3d(300, 20, 200), Eigen::Vector3d(300, 20, 200),
                       target);
      },
      "cannot hold the arm against gravity");
  NmtfSettings s;
  s.lambda = 0.0;
  expect_message([&] { NmtfController(chain, -puma_upper(), puma_upper(), target, s); }, "lambda");
  s = {};
  s.lambda = -1.0;
  expect_message([&] { NmtfController(chain, -puma_upper(), puma_upper(), target, s); }, "lambda");
  s = {};
  s.eta = 1.5;
  expect_message([&] { NmtfController(chain, -puma_upper(), puma_upper(), target, s); }, "eta");
  s = {};
  s.eta = std::nan("");
  expect_message([&] { NmtfController(chain, -puma_upper(), puma_upper(), target, s); }, "eta");
  expect_message(
      [&] {
        NmtfController(chain, -puma_upper(), puma_upper(), Eigen::Vector3d(0, std::nan(""), 0));
      },
      "q_target");
  expect_message(
      [&] { NmtfController(chain, Eigen::Vector3d(10, -400, -200), puma_upper(), target); },
      "u_lower < 0 < u_upper");
  expect_message([&] { NmtfController(chain, -puma_upper(), puma_upper(), Eigen::Vector2d(0, 0)); },
                 "q_target");
  NmtfController controller(chain, -puma_upper(), puma_upper(), target);
  NmtfSimulationOptions o;
  o.sampling_period = 0.0;
  expect_message([&] { simulate_nmtf(chain, controller, target, o); }, "sampling_period");
  o.sampling_period = -1e-3;
  expect_message([&] { simulate_nmtf(chain, controller, target, o); }, "sampling_period");
  o = {};
  expect_message([&] { simulate_nmtf(chain, controller, Eigen::Vector3d(0, std::nan(""), 0), o); },
                 "q_initial");
}

}  // namespace
}  // namespace mintime::control
