// Derivative and consistency checks on every ArmDynamics of the model factory.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/dynamics_derivatives.hpp"
#include "mintime/ode/dense_integrator.hpp"
#include "support/model_factory.hpp"
#include "support/random_state.hpp"

namespace mintime::models {
namespace {

using testing::kSeed;

Eigen::VectorXd random_state(const ArmDynamics& model, std::mt19937& rng) {
  const int n = model.dof();
  Eigen::VectorXd x(model.state_dim());
  x.head(n) = testing::random_configuration(model.chain(), rng);
  x.tail(model.state_dim() - n) = testing::random_vector(model.state_dim() - n, 2.0, rng);
  return x;
}

class ArmContract : public ::testing::TestWithParam<testing::NamedArm> {};

TEST_P(ArmContract, JacobiansMatchCentralDifferences) {
  const ArmDynamics& model = GetParam().model;
  ArmDerivatives derivatives(model);
  ArmDynamics::Data data(model);
  std::mt19937 rng(kSeed);
  const int nx = model.state_dim(), nu = model.control_dim();
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd x = random_state(model, rng), u = testing::random_vector(nu, 5.0, rng);
    Eigen::VectorXd f, fp, fm;
    Eigen::MatrixXd fx, fu;
    derivatives.jacobians(x, u, f, fx, fu);
    model.dynamics(data, x, u, fp);
    EXPECT_LT((f - fp).norm(), 1e-12 * (1.0 + f.norm()));
    for (int c = 0; c < nx + nu; ++c) {
      const double h = 1e-6;
      Eigen::VectorXd xp = x, xm = x, up = u, um = u;
      (c < nx ? xp[c] : up[c - nx]) += h;
      (c < nx ? xm[c] : um[c - nx]) -= h;
      model.dynamics(data, xp, up, fp);
      model.dynamics(data, xm, um, fm);
      const Eigen::VectorXd numeric = (fp - fm) / (2 * h);
      const Eigen::VectorXd exact =
          c < nx ? Eigen::VectorXd(fx.col(c)) : Eigen::VectorXd(fu.col(c - nx));
      EXPECT_LT((numeric - exact).norm(), 1e-6 * (1.0 + exact.norm() + f.norm()))
          << "column " << c << ", seed " << kSeed;
    }
  }
}

// The Hessian of lam' f against central differences of the (AD) gradient fz' lam.
TEST_P(ArmContract, LagrangianHessianMatchesDifferencesOfTheGradient) {
  const ArmDynamics& model = GetParam().model;
  ArmDerivatives derivatives(model);
  std::mt19937 rng(kSeed);
  const int nx = model.state_dim(), nu = model.control_dim(), n = nx + nu;
  const Eigen::VectorXd x = random_state(model, rng), u = testing::random_vector(nu, 5.0, rng);
  const Eigen::VectorXd lam = testing::random_vector(nx, 1.0, rng);
  const auto gradient = [&](const Eigen::VectorXd& z) {
    Eigen::VectorXd f;
    Eigen::MatrixXd fx, fu;
    derivatives.jacobians(z.head(nx), z.tail(nu), f, fx, fu);
    Eigen::VectorXd g(n);
    g << fx.transpose() * lam, fu.transpose() * lam;
    return g;
  };
  Eigen::VectorXd g;
  Eigen::MatrixXd H;
  derivatives.lagrangian_hessian(x, u, lam, g, H);
  Eigen::VectorXd z(n);
  z << x, u;
  EXPECT_LT((g - gradient(z)).norm(), 1e-10 * (1.0 + g.norm()));
  EXPECT_LT((H - H.transpose()).norm(), 1e-12 * (1.0 + H.norm()));
  for (int c = 0; c < n; ++c) {
    const double h = 1e-6;
    Eigen::VectorXd zp = z, zm = z;
    zp[c] += h;
    zm[c] -= h;
    const Eigen::VectorXd numeric = (gradient(zp) - gradient(zm)) / (2 * h);
    EXPECT_LT((numeric - H.col(c)).norm(), 1e-5 * (1.0 + H.norm())) << "column " << c;
  }
}

// The structured derivatives against differentiating f as a whole (two exact methods).
TEST_P(ArmContract, StructuredDerivativesEqualWholeFunctionAD) {
  const ArmDynamics& model = GetParam().model;
  ArmDerivatives fast(model);
  DynamicsDerivatives<ArmDynamicsTpl> whole(model);
  std::mt19937 rng(kSeed + 1);
  const int nx = model.state_dim(), nu = model.control_dim();
  const Eigen::VectorXd x = random_state(model, rng), u = testing::random_vector(nu, 5.0, rng);
  const Eigen::VectorXd lam = testing::random_vector(nx, 1.0, rng);
  Eigen::VectorXd f1, f2, g1, g2;
  Eigen::MatrixXd fx1, fu1, fx2, fu2, H1, H2;
  fast.jacobians(x, u, f1, fx1, fu1);
  whole.jacobians(x, u, f2, fx2, fu2);
  EXPECT_LT((f1 - f2).norm(), 1e-12 * (1.0 + f1.norm()));
  EXPECT_LT((fx1 - fx2).norm(), 1e-10 * (1.0 + fx1.norm()));
  EXPECT_LT((fu1 - fu2).norm(), 1e-10 * (1.0 + fu1.norm()));
  fast.lagrangian_hessian(x, u, lam, g1, H1);
  whole.lagrangian_hessian(x, u, lam, g2, H2);
  EXPECT_LT((g1 - g2).norm(), 1e-10 * (1.0 + g1.norm()));
  EXPECT_LT((H1 - H2).norm(), 1e-9 * (1.0 + H1.norm()));
}

// The shortcuts the optimal-control layer takes: B(x) alone, and everything from one pass.
TEST_P(ArmContract, InputMatrixAndSecondOrderEqualTheSeparateCalls) {
  const ArmDynamics& model = GetParam().model;
  ArmDerivatives derivatives(model);
  std::mt19937 rng(kSeed + 2);
  const int nx = model.state_dim(), nu = model.control_dim();
  const Eigen::VectorXd x = random_state(model, rng), u = testing::random_vector(nu, 5.0, rng);
  const Eigen::VectorXd lam = testing::random_vector(nx, 1.0, rng);
  Eigen::VectorXd f, f2, g, g2;
  Eigen::MatrixXd fx, fu, fx2, fu2, B, H, H2;
  derivatives.jacobians(x, u, f, fx, fu);
  derivatives.lagrangian_hessian(x, u, lam, g, H);
  derivatives.input_matrix(x, B);
  EXPECT_LT((B - fu).norm(), 1e-12 * (1.0 + fu.norm()));
  derivatives.second_order(x, u, lam, f2, fx2, fu2, g2, H2);
  EXPECT_EQ((f2 - f).norm(), 0.0);
  EXPECT_EQ((fx2 - fx).norm(), 0.0);
  EXPECT_EQ((fu2 - fu).norm(), 0.0);
  EXPECT_EQ((g2 - g).norm(), 0.0);
  EXPECT_EQ((H2 - H).norm(), 0.0);
}

// The reverse sweep's fx' lam (and the f beside it) and the input matrix from M_eff alone against
// the full Jacobians, several states.
TEST_P(ArmContract, AdjointEqualsTheTransposedJacobianTimesLam) {
  const ArmDynamics& model = GetParam().model;
  ArmDerivatives derivatives(model);
  std::mt19937 rng(kSeed + 3);
  const int nx = model.state_dim(), nu = model.control_dim();
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd x = random_state(model, rng), u = testing::random_vector(nu, 5.0, rng);
    const Eigen::VectorXd lam = testing::random_vector(nx, 1.0, rng);
    Eigen::VectorXd f, f2, adjoint;
    Eigen::MatrixXd fx, fu, B;
    derivatives.jacobians(x, u, f, fx, fu);
    derivatives.value_and_adjoint(x, u, lam, f2, adjoint);
    const Eigen::VectorXd expected = fx.transpose() * lam;
    EXPECT_LT((f2 - f).norm(), 1e-12 * (1.0 + f.norm())) << "trial " << trial;
    EXPECT_LT((adjoint - expected).norm(), 1e-12 * (1.0 + expected.norm())) << "trial " << trial;
    derivatives.input_matrix(x, B);
    EXPECT_LT((B - fu).norm(), 1e-12 * (1.0 + fu.norm())) << "trial " << trial;
  }
}

// M_eff(q)'s factor is kept from call to call at the same q: calls that alternate between
// configurations, and between states with one q and different velocities, give bit for bit what
// a fresh instance gives at each state.
TEST_P(ArmContract, KeptMassFactorNeverGoesStale) {
  const ArmDynamics& model = GetParam().model;
  ArmDerivatives kept(model);
  ArmDynamics::Data data(model);
  std::mt19937 rng(kSeed + 4);
  const int n = model.dof(), nx = model.state_dim(), nu = model.control_dim();
  const Eigen::VectorXd u = testing::random_vector(nu, 5.0, rng);
  const Eigen::VectorXd lam = testing::random_vector(nx, 1.0, rng);
  const Eigen::VectorXd a = random_state(model, rng), b = random_state(model, rng);
  Eigen::VectorXd other_rates = a;  // a's q, b's rates
  other_rates.tail(nx - n) = b.tail(nx - n);
  const Eigen::VectorXd& c = other_rates;
  for (const Eigen::VectorXd* x : {&a, &b, &a, &c, &a, &a, &b, &c}) {
    Eigen::VectorXd f1, f2, adjoint1, adjoint2, rate1, rate2;
    Eigen::MatrixXd B1, B2;
    kept.input_matrix(*x, B1);
    ArmDerivatives(model).input_matrix(*x, B2);
    EXPECT_EQ((B1 - B2).norm(), 0.0);
    kept.value_and_adjoint(*x, u, lam, f1, adjoint1);
    ArmDerivatives(model).value_and_adjoint(*x, u, lam, f2, adjoint2);
    EXPECT_EQ((f1 - f2).norm(), 0.0);
    EXPECT_EQ((adjoint1 - adjoint2).norm(), 0.0);
    model.dynamics(data, *x, u, rate1);
    ArmDynamics::Data fresh_data(model);
    model.dynamics(fresh_data, *x, u, rate2);
    EXPECT_EQ((rate1 - rate2).norm(), 0.0);
    // M_eff(q_b)^-1 e_1 after the state's dynamics, against a new Data's.
    Eigen::VectorXd column = Eigen::VectorXd::Unit(n, 0), fresh_column = column;
    model.factor_effective_mass(data, b.head(n)).solve_in_place(column);
    ArmDynamics::Data other(model);
    model.factor_effective_mass(other, b.head(n)).solve_in_place(fresh_column);
    EXPECT_EQ((column - fresh_column).norm(), 0.0);
  }
}

// The closed form of planar two-link arms against the spatial recursions (two exact methods):
// every output of every call, several states, wherever the closed form is in use.
class ClosedFormContract : public ::testing::TestWithParam<testing::NamedArm> {};

TEST_P(ClosedFormContract, ClosedFormEqualsTheRecursions) {
  const ArmDynamics& model = GetParam().model;
  ArmDerivatives closed(model), recursive(model, ArmDerivatives::Kernel::recursive);
  ASSERT_TRUE(closed.closed_form());
  EXPECT_FALSE(recursive.closed_form());
  std::mt19937 rng(kSeed + 4);
  const int nx = model.state_dim(), nu = model.control_dim();
  const auto close = [](const auto& a, const auto& b) {
    return (a - b).norm() <= 1e-11 * (1.0 + b.norm());
  };
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd x = random_state(model, rng), u = testing::random_vector(nu, 5.0, rng);
    const Eigen::VectorXd lam = testing::random_vector(nx, 1.0, rng);
    const Eigen::VectorXd elsewhere = random_state(model, rng);
    Eigen::VectorXd f1, f2, a1, a2, g1, g2, scratch;
    Eigen::MatrixXd fx1, fu1, fx2, fu2, H1, H2, B1, B2, scratch_matrix;
    // Each call after one at another state: nothing may carry over from the call before.
    const auto visit_elsewhere = [&] {
      closed.value(elsewhere, u, scratch);
      closed.input_matrix(elsewhere, scratch_matrix);
    };
    visit_elsewhere();
    closed.value(x, u, f1);
    recursive.value(x, u, f2);
    EXPECT_TRUE(close(f1, f2)) << "value, trial " << trial;
    visit_elsewhere();
    closed.value_and_adjoint(x, u, lam, f1, a1);
    recursive.value_and_adjoint(x, u, lam, f2, a2);
    EXPECT_TRUE(close(f1, f2) && close(a1, a2)) << "value_and_adjoint, trial " << trial;
    visit_elsewhere();
    closed.second_order(x, u, lam, f1, fx1, fu1, g1, H1);
    recursive.second_order(x, u, lam, f2, fx2, fu2, g2, H2);
    EXPECT_TRUE(close(fx1, fx2) && close(fu1, fu2)) << "jacobians, trial " << trial;
    EXPECT_TRUE(close(g1, g2) && close(H1, H2)) << "hessian, trial " << trial;
    visit_elsewhere();
    closed.input_matrix(x, B1);
    recursive.input_matrix(x, B2);
    EXPECT_TRUE(close(B1, B2)) << "input_matrix, trial " << trial;
  }
}

// A configuration that is not finite gives NaN rates and derivatives, never a stale value, and
// leaves nothing behind: the next call at a finite state is bit for bit a fresh instance's.
TEST_P(ClosedFormContract, NonFiniteStateGivesNaNAndLeavesNoTrace) {
  const ArmDynamics& model = GetParam().model;
  ArmDerivatives closed(model);
  std::mt19937 rng(kSeed + 5);
  const int nx = model.state_dim(), nu = model.control_dim();
  const Eigen::VectorXd u = testing::random_vector(nu, 5.0, rng);
  const Eigen::VectorXd lam = testing::random_vector(nx, 1.0, rng);
  const Eigen::VectorXd x = random_state(model, rng);
  // q1 too: without gravity the closed form's configuration does not depend on it.
  for (const int joint : {0, 1}) {
    Eigen::VectorXd bad = x;
    bad[joint] = std::numeric_limits<double>::quiet_NaN();
    Eigen::VectorXd f, adjoint, gradient;
    Eigen::MatrixXd fx, fu, hessian, B;
    closed.value(x, u, f);  // a good factor kept first: the bad call must not reuse it
    closed.value_and_adjoint(bad, u, lam, f, adjoint);
    EXPECT_TRUE(f.segment(2, 2).array().isNaN().all());
    EXPECT_TRUE(adjoint.array().isNaN().all());
    closed.second_order(bad, u, lam, f, fx, fu, gradient, hessian);
    EXPECT_TRUE(fx.row(2).array().isNaN().all() && fx.row(3).array().isNaN().all());
    EXPECT_TRUE(hessian.array().isNaN().all());
    closed.input_matrix(bad, B);
    if (model.form() != ArmStateForm::voltage_current) {
      EXPECT_TRUE(B.array().isNaN().all());
    }

    Eigen::VectorXd f_fresh, adjoint_fresh, gradient_fresh;
    Eigen::MatrixXd fx_fresh, fu_fresh, hessian_fresh;
    closed.second_order(x, u, lam, f, fx, fu, gradient, hessian);
    ArmDerivatives(model).second_order(x, u, lam, f_fresh, fx_fresh, fu_fresh, gradient_fresh,
                                       hessian_fresh);
    EXPECT_EQ((f - f_fresh).norm(), 0.0);
    EXPECT_EQ((fx - fx_fresh).norm(), 0.0);
    EXPECT_EQ((hessian - hessian_fresh).norm(), 0.0);
    closed.value_and_adjoint(bad, u, lam, f, adjoint);
    closed.value_and_adjoint(x, u, lam, f, adjoint);
    ArmDerivatives(model).value_and_adjoint(x, u, lam, f_fresh, adjoint_fresh);
    EXPECT_EQ((adjoint - adjoint_fresh).norm(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(AllArms, ArmContract, ::testing::ValuesIn(testing::all_arms()),
                         [](const auto& info) { return info.param.name; });

std::vector<testing::NamedArm> closed_form_arms() {
  std::vector<testing::NamedArm> out;
  for (auto& arm : testing::all_arms())
    if (ArmDerivatives(arm.model).closed_form()) out.push_back(std::move(arm));
  return out;
}
INSTANTIATE_TEST_SUITE_P(PlanarTwoLinkArms, ClosedFormContract,
                         ::testing::ValuesIn(closed_form_arms()),
                         [](const auto& info) { return info.param.name; });

/// Integrates an ArmDynamics under a given voltage history; returns the final state.
template <class Input>
Eigen::VectorXd simulate(const ArmDynamics& model, Eigen::VectorXd x0, double duration,
                         Input u_of_t, double tolerance = 1e-11) {
  ArmDynamics::Data data(model);
  Eigen::VectorXd x(model.state_dim()), dx(model.state_dim());
  ode::IntegratorOptions options;
  options.absolute_tolerance = options.relative_tolerance = tolerance;
  ode::DenseIntegrator integrator(
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& xs, Eigen::Ref<Eigen::VectorXd> d) {
        x = xs;
        model.dynamics(data, x, u_of_t(t), dx);
        d = dx;
      },
      model.state_dim(), options);
  integrator.initialize(0.0, x0);
  EXPECT_EQ(integrator.run(duration).status, Status::success);
  return integrator.state();
}

Eigen::VectorXd voltages(double t) {
  return Eigen::Vector2d(8.0 * std::sin(3.0 * t), -6.0 * std::cos(2.0 * t));
}

// Paper 001's third-order form (q, dq, ddq) and the current form (q, dq, i) are one model.
TEST(ArmForms, JerkAndCurrentFormsAgree) {
  const auto arm = pedro_two_link_arm();
  const ArmDynamics current(arm.chain, arm.motors, ArmStateForm::voltage_current);
  const ArmDynamics jerk(arm.chain, arm.motors, ArmStateForm::voltage_jerk);
  Eigen::VectorXd xc(6);
  xc << 0.1, -0.2, 0.5, -0.3, 1.0, -2.0;  // q, dq, i
  ArmDynamics::Data data(current);
  Eigen::VectorXd dxc;
  current.dynamics(data, xc, voltages(0.0), dxc);
  Eigen::VectorXd xj(6);
  xj << xc.head(4), dxc.segment(2, 2);  // q, dq, ddq consistent with i
  const Eigen::VectorXd end_c = simulate(current, xc, 0.5, voltages);
  const Eigen::VectorXd end_j = simulate(jerk, xj, 0.5, voltages);
  EXPECT_LT((end_c.head(4) - end_j.head(4)).norm(), 1e-8);
  ArmDynamics::Data jerk_data(jerk);
  const Eigen::VectorXd i_from_jerk = jerk.currents(jerk_data, end_j, voltages(0.5));
  EXPECT_LT((i_from_jerk - end_c.tail(2)).norm(), 1e-7);
}

// L -> 0: the current form approaches the second-order voltage model, the gap shrinking with L.
TEST(ArmForms, VanishingInductanceGivesTheStaticModel) {
  auto arm = pedro_two_link_arm();
  const ArmDynamics reduced(arm.chain, arm.motors, ArmStateForm::voltage_static);
  Eigen::VectorXd x0(4);
  x0 << 0.1, -0.2, 0.5, -0.3;
  const Eigen::VectorXd reference = simulate(reduced, x0, 0.2, voltages);
  std::vector<double> gaps;
  for (double L : {1e-3, 1e-4}) {
    for (auto& m : arm.motors) m.inductance = L;
    const ArmDynamics full(arm.chain, arm.motors, ArmStateForm::voltage_current);
    ArmDynamics::Data data(full);
    Eigen::VectorXd x(6);
    x << x0, reduced.currents(data, Eigen::VectorXd(x0), voltages(0.0));
    const Eigen::VectorXd end = simulate(full, x, 0.2, voltages, 1e-9);
    gaps.push_back((end.head(4) - reference).norm());
  }
  EXPECT_LT(gaps[1], gaps[0] / 5.0);
  EXPECT_LT(gaps[1], 1e-3);
}

// u i = R i^2 + d/dt(L i^2 / 2) + N Ke dq i per motor, and N Kt i dq is the mechanical power into
// the arm and rotors. So the energy supplied equals resistive losses + magnetic energy + change of
// mechanical energy + the integral of N (Ke - Kt) dq i (zero for an ideal motor, Ke = Kt).
TEST(ArmForms, PowerBalanceOfTheMotorModel) {
  for (bool ideal : {true, false}) {
    auto arm = pedro_two_link_arm();
    if (ideal)
      for (auto& m : arm.motors) m.back_emf_constant = m.torque_constant;
    const ArmDynamics model(arm.chain, arm.motors, ArmStateForm::voltage_current, true);
    ArmDynamics::Data data(model);
    SerialChainData<double> chain_data(arm.chain);
    // Augmented state: x (6), supplied energy, resistive loss, mismatch term.
    const auto rhs = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                         Eigen::Ref<Eigen::VectorXd> dy) {
      Eigen::VectorXd x = y.head(6), dx;
      const Eigen::VectorXd u = voltages(t);
      model.dynamics(data, x, u, dx);
      dy.head(6) = dx;
      dy[6] = dy[7] = dy[8] = 0.0;
      for (int j = 0; j < 2; ++j) {
        const DcMotor& m = arm.motors[j];
        const double i = x[4 + j], dq = x[2 + j];
        dy[6] += u[j] * i;
        dy[7] += m.resistance * i * i;
        dy[8] += m.gear_ratio * (m.back_emf_constant - m.torque_constant) * dq * i;
      }
    };
    const auto stored = [&](const Eigen::VectorXd& y) {
      const Eigen::VectorXd q = y.head(2), dq = y.segment(2, 2);
      double e = kinetic_energy(arm.chain, chain_data, q, dq) + potential_energy(arm.chain, q);
      for (int j = 0; j < 2; ++j) {
        e += 0.5 * arm.motors[j].reflected_inertia() * dq[j] * dq[j];
        e += 0.5 * arm.motors[j].inductance * y[4 + j] * y[4 + j];
      }
      return e;
    };
    ode::IntegratorOptions options;
    options.absolute_tolerance = options.relative_tolerance = 1e-11;
    ode::DenseIntegrator integrator(rhs, 9, options);
    Eigen::VectorXd y0 = Eigen::VectorXd::Zero(9);
    y0.head(6) << 0.1, -0.2, 0.5, -0.3, 1.0, -2.0;
    integrator.initialize(0.0, y0);
    ASSERT_EQ(integrator.run(1.0).status, Status::success);
    const Eigen::VectorXd y = integrator.state();
    const double balance = y[6] - y[7] - (stored(y) - stored(y0)) - y[8];
    EXPECT_LT(std::abs(balance), 1e-8 * y[6]) << (ideal ? "ideal motor" : "paper motor");
    if (!ideal) {
      EXPECT_GT(std::abs(y[8]), 1e-4 * y[6]);  // the paper's Ke != Kt does show
    }
  }
}

// Which arms the closed form claims: two parallel, equally directed revolute axes, outside the
// jerk form; whatever the frames, offsets and gravity.
TEST(PlanarTwoLinkClosedForm, AppliesExactlyToPlanarTwoLinkArms) {
  const auto pedro = pedro_two_link_arm();
  const auto claims = [&](const SerialChain& chain, ArmStateForm form) {
    return ArmDerivatives(
               ArmDynamics(chain,
                           form == ArmStateForm::torque ? std::vector<DcMotor>{} : pedro.motors,
                           form))
        .closed_form();
  };
  EXPECT_TRUE(claims(pedro.chain, ArmStateForm::voltage_current));
  EXPECT_TRUE(claims(pedro.chain, ArmStateForm::voltage_static));
  EXPECT_TRUE(claims(pedro.chain, ArmStateForm::torque));
  EXPECT_FALSE(claims(pedro.chain, ArmStateForm::voltage_jerk));
  EXPECT_TRUE(claims(from_urdf_string(testing::pedro_arm_urdf()), ArmStateForm::torque));
  EXPECT_TRUE(claims(testing::tilted_planar_two_link(), ArmStateForm::torque));
  EXPECT_FALSE(claims(testing::tilted_planar_two_link(true), ArmStateForm::torque));
  EXPECT_FALSE(claims(testing::tilted_planar_two_link(false, 0.6435), ArmStateForm::torque));
  // Off parallel by 1e-7 rad the axes pass as parallel (to 1e-12 in their dot product), and the
  // comparison with the recursions turns the closed form down.
  EXPECT_FALSE(claims(testing::tilted_planar_two_link(false, 1e-7), ArmStateForm::torque));
  EXPECT_FALSE(claims(scara_like(), ArmStateForm::torque));
  EXPECT_FALSE(claims(puma600_three_joints(), ArmStateForm::torque));
}

}  // namespace
}  // namespace mintime::models
