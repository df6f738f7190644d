#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/weight_continuation.hpp"
#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/dh.hpp"
#include "mintime/ocp/dynamics_interface.hpp"
#include "support/solution_expectations.hpp"

namespace mintime::indirect {
namespace {

/// Two decoupled double integrators x_j'' = b_j u_j (states (x1, x2, v1, v2)): linear, so the
/// Hessian of lam' f is zero.
class TwoChannels final : public ocp::DifferentiableDynamics {
 public:
  TwoChannels(double b1, double b2) : b_(b1, b2) {}
  int state_dim() const override { return 4; }
  int control_dim() const override { return 2; }
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) override {
    f.resize(4);
    f << x[2], x[3], b_[0] * u[0], b_[1] * u[1];
    fx.setZero(4, 4);
    fx(0, 2) = fx(1, 3) = 1.0;
    fu.setZero(4, 2);
    fu(2, 0) = b_[0];
    fu(3, 1) = b_[1];
  }
  void lagrangian_hessian(const Eigen::VectorXd&, const Eigen::VectorXd&,
                          const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                          Eigen::MatrixXd& H) override {
    gradient.resize(6);
    gradient << 0, 0, lam[0], lam[1], b_[0] * lam[2], b_[1] * lam[3];
    H.setZero(6, 6);
  }

 private:
  Eigen::Vector2d b_;
};

ocp::TimeEnergyProblem two_channel_move(const Eigen::Vector2d& distance,
                                        const Eigen::Vector2d& weights) {
  ocp::TimeEnergyProblem p;
  p.initial_state = Eigen::VectorXd::Zero(4);
  p.final_state = Eigen::VectorXd::Zero(4);
  p.final_state.head(2) = distance;
  p.control_lower = Eigen::VectorXd::Constant(2, -1e4);  // never reached: the closed form holds
  p.control_upper = Eigen::VectorXd::Constant(2, 1e4);
  p.weights = weights;
  return p;
}

// Unsaturated rest-to-rest moves d_j in T take u_j = 6 d_j / (b_j T^2) (1 - 2 t / T), so
// J = T + 6 eps sum_j W_j d_j^2 / (b_j^2 T^3), least at T = (18 eps sum_j W_j d_j^2 / b_j^2)^(1/4).
double closed_form_time(double eps, const Eigen::Vector2d& b, const Eigen::Vector2d& d,
                        const Eigen::Vector2d& W) {
  const double sum = (W.array() * d.array().square() / b.array().square()).sum();
  return std::pow(18.0 * eps * sum, 0.25);
}

TEST(InputBalancedWeights, SquaredInputColumnsAtTheProblemsGeometricMean) {
  TwoChannels dynamics(2.0, 0.5);
  const Eigen::Vector2d d(1.0, 2.0);
  const Eigen::VectorXd unit = input_balanced_weights(dynamics, two_channel_move(d, {1.0, 1.0}));
  ASSERT_EQ(unit.size(), 2);
  EXPECT_NEAR(unit[0], 4.0, 1e-12);  // b^2 = (4, 1/4), geometric mean 1
  EXPECT_NEAR(unit[1], 0.25, 1e-12);
  const Eigen::VectorXd scaled = input_balanced_weights(dynamics, two_channel_move(d, {9.0, 1.0}));
  EXPECT_NEAR(scaled[0], 12.0, 1e-12);  // the geometric mean of (9, 1) is 3
  EXPECT_NEAR(scaled[1], 0.75, 1e-12);
  TwoChannels dead(1.0, 0.0);
  EXPECT_EQ(input_balanced_weights(dead, two_channel_move(d, {1.0, 1.0})).size(), 0);
}

TEST(ContinueInWeights, ReachesTheClosedFormOfTheTargetWeights) {
  const Eigen::Vector2d b(1.0, 3.0), d(1.0, 2.0), from(1.0, 1.0), to(8.0, 0.05);
  TwoChannels dynamics(b[0], b[1]);
  ContinuationOptions options;
  options.eps_start = 1.0;
  options.eps_end = 0.1;
  options.balanced_weights_start = false;
  const IndirectSolution start = solve_time_energy(dynamics, two_channel_move(d, from), options);
  ASSERT_EQ(start.status, Status::success) << start.message;
  EXPECT_NEAR(start.final_time, closed_form_time(0.1, b, d, from), 1e-6);

  const ocp::TimeEnergyProblem target = two_channel_move(d, to);
  options.intermediate_tolerance = 0.0;  // every step's T is then a result
  const IndirectSolution s = continue_in_weights(dynamics, target, start, from, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_EQ(s.eps, 0.1);
  EXPECT_NEAR(s.final_time, closed_form_time(0.1, b, d, to), 1e-6);
  EXPECT_GT(std::abs(s.final_time - start.final_time), 0.1);  // the weights matter here
  EXPECT_NE(s.log.back().message.find("weights s = 1"), std::string::npos) << s.log.back().message;
  // Each step at W(s) = from^(1 - s) to^s, read from its log entry.
  int steps = 0;
  for (std::size_t k = start.log.size(); k < s.log.size(); ++k) {
    const ContinuationStep& step = s.log[k];
    const std::size_t at = step.message.find("weights s = ");
    ASSERT_NE(at, std::string::npos) << step.message;
    const double sk = std::stod(step.message.substr(at + 12));
    const Eigen::Vector2d W = (from.array().log() * (1.0 - sk) + to.array().log() * sk).exp();
    ASSERT_TRUE(step.accepted) << step.message;
    EXPECT_NEAR(step.final_time, closed_form_time(0.1, b, d, W), 1e-6) << step.message;
    ++steps;
  }
  EXPECT_GE(steps, 2);

  options.max_steps = 1;  // one step of 1/4: the continuation stops short, and says so
  const IndirectSolution short_of = continue_in_weights(dynamics, target, start, from, options);
  EXPECT_EQ(short_of.status, Status::not_converged);
  EXPECT_NE(short_of.message.find("stalled at s = 0.25"), std::string::npos) << short_of.message;
  // It names the weights of its last solution, W(1/4) = (8^(1/4), 0.05^(1/4)), and that
  // solution is the closed form's for them.
  EXPECT_NE(short_of.message.find("for W = [1.68, 0.473]"), std::string::npos) << short_of.message;
  EXPECT_NEAR(
      short_of.final_time,
      closed_form_time(0.1, b, d, Eigen::Vector2d(std::pow(8.0, 0.25), std::pow(0.05, 0.25))),
      1e-6);
  testing::expect_checks_pass(dynamics, target, s);
}

TEST(ContinueInWeights, RejectsBadStarts) {
  TwoChannels dynamics(1.0, 1.0);
  const ocp::TimeEnergyProblem p = two_channel_move({1.0, 1.0}, {1.0, 1.0});
  IndirectSolution none;
  EXPECT_THROW(continue_in_weights(dynamics, p, none, Eigen::Vector2d(1.0, 1.0)), InvalidArgument);
  ContinuationOptions options;
  options.eps_start = 1.0;
  options.eps_end = 0.5;
  const IndirectSolution s = solve_time_energy(dynamics, p, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_THROW(continue_in_weights(dynamics, p, s, Eigen::Vector2d(1.0, -1.0)), InvalidArgument);
  EXPECT_THROW(continue_in_weights(dynamics, p, s, Eigen::Vector3d(1.0, 1.0, 1.0)),
               InvalidArgument);
}

// A planar 3-link arm in a vertical plane (rods 0.4 / 0.3 / 0.2 m, 4 / 2.5 / 1 kg, 80 / 40 / 10
// N m). Its minimum-torque-energy start has the light last link swing far and act as a reaction
// wheel, out of Newton's reach from any guessed path; with the input-balanced weights the start
// is a smooth motion, and the weights then change to W = 1 near the time-optimal limit.
TEST(SolveTimeEnergy, ThreeLinkArmSolvesThroughBalancedWeights) {
  const double deg = std::numbers::pi / 180.0;
  const std::vector<models::DhRow> table{{0.4}, {0.3}, {0.2}};
  const Eigen::Vector3d back(-1.0, 0.0, 0.0);
  const std::vector<models::RigidBodyInertia> bodies{models::RigidBodyInertia::rod(4.0, 0.4, back),
                                                     models::RigidBodyInertia::rod(2.5, 0.3, back),
                                                     models::RigidBodyInertia::rod(1.0, 0.2, back)};
  models::JointLimits limits = models::JointLimits::unlimited(3);
  limits.effort << 80.0, 40.0, 10.0;
  const models::SerialChain chain =
      models::from_dh(table, models::DhConvention::standard, bodies, {0.0, -9.81, 0.0}, limits);
  ocp::DynamicsAdapter<models::ArmDerivatives> dynamics(
      models::ArmDerivatives(models::ArmDynamics(chain, {}, models::ArmStateForm::torque)));
  ocp::TimeEnergyProblem move;
  move.initial_state = Eigen::VectorXd::Zero(6);
  move.final_state = Eigen::VectorXd::Zero(6);
  move.final_state.head(3) << 71 * deg, 67 * deg, -43 * deg;
  move.control_upper = limits.effort;
  move.control_lower = -limits.effort;
  ContinuationOptions options;
  options.eps_start = 0.1;
  options.eps_end = 1e-5;
  options.collocation.tolerance = 1e-6;

  options.balanced_weights_start = false;
  const IndirectSolution given = solve_time_energy(dynamics, move, options);
  EXPECT_NE(given.status, Status::success);

  options.balanced_weights_start = true;
  const IndirectSolution s = solve_time_energy(dynamics, move, options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NE(s.message.find("input-balanced weights"), std::string::npos) << s.message;
  EXPECT_EQ(s.eps, 1e-5);
  testing::expect_checks_pass(dynamics, move, s, {.final_state_error = 1e-5});  // with W = 1
  EXPECT_GT(saturated_time_share(move, s, 0.01), 0.5);  // near bang-bang at eps = 1e-5
  // Near the time-optimal limit the weights hardly matter: the balanced weights' own solution
  // takes about as long.
  ocp::TimeEnergyProblem balanced = move;
  balanced.weights = input_balanced_weights(dynamics, move);
  const IndirectSolution b = solve_time_energy(dynamics, balanced, options);
  ASSERT_EQ(b.status, Status::success) << b.message;
  EXPECT_NEAR(s.final_time, b.final_time, 2e-3 * b.final_time);
  EXPECT_NE(s.final_time, b.final_time);
}

}  // namespace
}  // namespace mintime::indirect
