#include "mintime/models/arm_derivatives.hpp"

#include <optional>
#include <tuple>
#include <utility>

#include "jerk_residual_derivatives.hpp"
#include "mintime/models/inverse_dynamics_derivatives.hpp"
#include "planar_arm_derivatives.hpp"
#include "planar_two_link.hpp"

namespace mintime::models {
namespace {

/// hessian = -P' W P with P = dw/dz = [E; A], E = [I 0] picking m out of z (nm of the nz
/// variables). R_nl is linear in a, so W's a-a block is zero and P' W P = E' W_mm E + E' W_ma A +
/// (E' W_ma A)'; W is symmetric up to rounding, its two (m, a) blocks are averaged (in W). Sizes
/// fixed at compile time where NM > 0 (two-joint arms: Eigen's fixed-size code, without the
/// run-time-sized expressions' set-up, which costs more than their arithmetic at these sizes),
/// the same operations in the same order at every size.
template <int NM, int N, int NZ>
void lagrangian_hessian(Eigen::MatrixXd& W_storage, const Eigen::MatrixXd& A_storage,
                        Eigen::MatrixXd& WA_storage, Eigen::MatrixXd& hessian_storage, int nm,
                        int n, int nz) {
  constexpr int kW = NM > 0 ? NM + N : Eigen::Dynamic;
  constexpr int kM = NM > 0 ? NM : Eigen::Dynamic, kN = NM > 0 ? N : Eigen::Dynamic;
  constexpr int kZ = NM > 0 ? NZ : Eigen::Dynamic;
  Eigen::Map<Eigen::Matrix<double, kW, kW>> W(W_storage.data(), nm + n, nm + n);
  const Eigen::Map<const Eigen::Matrix<double, kN, kZ>> A(A_storage.data(), n, nz);
  WA_storage.resize(nm, nz);
  Eigen::Map<Eigen::Matrix<double, kM, kZ>> WA(WA_storage.data(), nm, nz);
  hessian_storage.resize(nz, nz);
  Eigen::Map<Eigen::Matrix<double, kZ, kZ>> hessian(hessian_storage.data(), nz, nz);
  W.topRightCorner(nm, n) = 0.5 * (W.topRightCorner(nm, n) + W.bottomLeftCorner(n, nm).transpose());
  hessian.setZero();
  hessian.topLeftCorner(nm, nm) =
      -0.5 * (W.topLeftCorner(nm, nm) + W.topLeftCorner(nm, nm).transpose());
  WA.noalias() = W.topRightCorner(nm, n).lazyProduct(A);
  hessian.topRows(nm) -= WA;
  hessian.leftCols(nm) -= WA.transpose();
}

using LagrangianHessian = void (*)(Eigen::MatrixXd&, const Eigen::MatrixXd&, Eigen::MatrixXd&,
                                   Eigen::MatrixXd&, int, int, int);

/// The kernel for (nm, n, nz): the two-joint sizes (torque and static forms: nz = 6, current
/// form: nz = 8) fixed, every other at run time.
LagrangianHessian lagrangian_hessian_for(int nm, int n, int nz) {
  if (nm == 4 && n == 2 && nz == 6) return lagrangian_hessian<4, 2, 6>;
  if (nm == 4 && n == 2 && nz == 8) return lagrangian_hessian<4, 2, 8>;
  return lagrangian_hessian<0, 0, 0>;
}

}  // namespace

struct ArmDerivatives::Impl {
  ArmDynamics model;
  ArmDynamics::Data data;
  InverseDynamicsTangents<double> tangents;
  InverseDynamicsAdjoints<double> adjoints;
  Eigen::VectorXd g_q, g_dq, g_ddq;  // its gradient
  std::optional<detail::JerkResidualDerivatives> jerk;
  std::optional<detail::PlanarArmDerivatives> planar;  // the closed form, where it applies
  Eigen::MatrixXd Dq, Ddq;  // d ID / d q, d ID / d dq (Dq: dR_nl/dm in the jerk form)
  Eigen::VectorXd gain;     // B
  Eigen::MatrixXd A;        // da/dz, n x (nx + nu)
  Eigen::VectorXd f;
  Eigen::VectorXd a;                  // highest derivative at (x, u)
  Eigen::VectorXd mu;                 // M_eff^-1 lam_a
  Eigen::VectorXd residual_gradient;  // d(mu' R_nl)/dm, jerk form
  Eigen::MatrixXd W, WA;              // Hessian of mu' R_nl over (m, a); its (m, a) block times A
  Eigen::MatrixXd current_input;      // B = df/du of the current form: constant, diag(1 / L)
  LagrangianHessian lagrangian_hessian = lagrangian_hessian_for(nm(), n(), nx() + nu());

  Impl(ArmDynamics m, Kernel kernel) : model(std::move(m)), data(model), gain(model.input_gain()) {
    if (model.linear_in_current()) {
      current_input.setZero(nx(), nu());
      for (int j = 0; j < n(); ++j)
        current_input(2 * n() + j, j) = 1.0 / model.motors()[j].inductance;
    }
    if (model.form() == ArmStateForm::voltage_jerk) {
      jerk.emplace(model);
    } else if (kernel == Kernel::automatic) {
      if (auto closed = detail::PlanarTwoLink::identify(model.chain()))
        planar.emplace(model, *closed);
    }
  }

  int n() const { return model.dof(); }
  int nx() const { return model.state_dim(); }
  int nu() const { return model.control_dim(); }
  int nm() const { return model.mechanical_dim(); }
  /// First row of f's implicit block a: ddq (rows n..2n) or, in the jerk form, dddq (2n..3n).
  int a_row() const { return model.form() == ArmStateForm::voltage_jerk ? 2 * n() : n(); }

  /// The static form's back-emf damping of joint j, d R_j / d dq_j = N Kt N Ke / R [N m s].
  double static_damping(int j) const { return model.motors()[j].static_damping(); }
  /// The current form's L di_j/dt = u_j - R i_j - N Ke dq_j: d/d dq_j and d/d i_j of di_j/dt.
  std::pair<double, double> current_rates(int j) const {
    const DcMotor& motor = model.motors()[j];
    return {-motor.joint_back_emf() / motor.inductance, -motor.resistance / motor.inductance};
  }

  /// Index in z = (x, u) of the variable that enters R linearly for joint j.
  int linear_index(int j) const { return model.linear_in_current() ? 2 * n() + j : nx() + j; }

  /// Dq = dID/dq and Ddq = dID/d dq at (data.q, data.dq, a), after model.dynamics().
  void inverse_dynamics_tangent() {
    // The tangent recursion, on the joint transforms and Newton-Euler values at ddq = 0 that
    // dynamics() left in data, moved to ddq = a.
    detail::add_acceleration_terms(model.chain(), data.chain, a);
    detail::inverse_dynamics_tangent_pass(model.chain(), data.chain, tangents, data.dq, Dq, Ddq,
                                          true);
  }

  /// g_q, g_dq = d(mu' ID)/dq, d(mu' ID)/d dq at (data.q, data.dq, a), after model.dynamics().
  void inverse_dynamics_gradient() {
    detail::add_acceleration_terms(model.chain(), data.chain, a);
    detail::inverse_dynamics_gradient_pass(model.chain(), data.chain, adjoints, data.dq, mu, g_q,
                                           g_dq, g_ddq, true);
  }

  /// W = the Hessian of mu' ID over (q, dq, a), after inverse_dynamics_tangent().
  void inverse_dynamics_hessian_at_tangent() {
    models::inverse_dynamics_hessian(model.chain(), data.chain, tangents, adjoints, data.dq, mu, W);
  }

  /// f at (x, u), and A = da/dz (leaves M_eff factorised in data).
  void implicit_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    model.dynamics(data, x, u, f);  // sets data.q, data.dq and factorises M_eff
    const int n = this->n(), nm = this->nm(), nz = nx() + nu();
    a = f.segment(a_row(), n);
    A.setZero(n, nz);
    if (model.form() == ArmStateForm::voltage_jerk) {
      jerk->jacobian(x.head(nm), a, Dq);
      A.leftCols(nm) = -Dq;
    } else {
      // R_nl = ID(q, dq, a) + J a (+ N Kt N Ke / R dq for L = 0).
      inverse_dynamics_tangent();
      A.leftCols(n) = -Dq;
      A.middleCols(n, n) = -Ddq;
      if (model.form() == ArmStateForm::voltage_static) {
        for (int j = 0; j < n; ++j) A(j, n + j) -= static_damping(j);
      }
    }
    for (int r = 0; r < n; ++r) A(r, linear_index(r)) = gain[r];
    const auto& factor = model.effective_mass_factor(data);
    if (!factor.ok()) {
      A.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    // Only dR/dm and the linear columns are nonzero; the rest of A stays zero.
    factor.solve_columns_in_place(&A(0, 0), nm, A.outerStride());
    factor.solve_columns_in_place(&A(0, linear_index(0)), n, A.outerStride());
  }
};

ArmDerivatives::ArmDerivatives(ArmDynamics model, Kernel kernel)
    : impl_(std::make_unique<Impl>(std::move(model), kernel)) {}
ArmDerivatives::~ArmDerivatives() = default;
ArmDerivatives::ArmDerivatives(ArmDerivatives&&) noexcept = default;
ArmDerivatives& ArmDerivatives::operator=(ArmDerivatives&&) noexcept = default;

const ArmDynamics& ArmDerivatives::model() const {
  return impl_->model;
}
bool ArmDerivatives::closed_form() const {
  return impl_->planar.has_value();
}
int ArmDerivatives::state_dim() const {
  return impl_->nx();
}
int ArmDerivatives::control_dim() const {
  return impl_->nu();
}

void ArmDerivatives::value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) {
  if (impl_->planar) return impl_->planar->value(x, u, f);
  impl_->model.dynamics(impl_->data, x, u, f);
}

void ArmDerivatives::jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                               Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) {
  Impl& m = *impl_;
  if (m.planar) return m.planar->jacobians(x, u, f, fx, fu);
  check::size("ArmDerivatives x", m.nx(), x.size());
  check::size("ArmDerivatives u", m.nu(), u.size());
  m.implicit_jacobian(x, u);
  const int n = m.n(), nx = m.nx();
  f = m.f;
  fx.setZero(nx, nx);
  fu.setZero(nx, m.nu());
  // Kinematic rows: dq/dt = dq (and d(dq)/dt = ddq in the jerk form).
  const int a_row = m.a_row();
  for (int i = 0; i < a_row; ++i) fx(i, i + n) = 1.0;
  // The implicit block: a is the acceleration (rows n..2n) or the jerk (rows 2n..3n). Element by
  // element: run-time-sized block copies cost more in set-up than the few values they move.
  for (int c = 0; c < nx + m.nu(); ++c) {
    double* const to = c < nx ? &fx(a_row, c) : &fu(a_row, c - nx);
    const double* const from = &m.A(0, c);
    for (int r = 0; r < n; ++r) to[r] = from[r];
  }
  if (m.model.form() == ArmStateForm::voltage_current) {
    for (int j = 0; j < n; ++j) {
      std::tie(fx(2 * n + j, n + j), fx(2 * n + j, 2 * n + j)) = m.current_rates(j);
      fu(2 * n + j, j) = 1.0 / m.model.motors()[j].inductance;
    }
  }
}

void ArmDerivatives::value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                       const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                                       Eigen::VectorXd& adjoint) {
  Impl& m = *impl_;
  if (m.planar) return m.planar->value_and_adjoint(x, u, lam, f, adjoint);
  check::size("ArmDerivatives x", m.nx(), x.size());
  check::size("ArmDerivatives u", m.nu(), u.size());
  check::size("ArmDerivatives lam", m.nx(), lam.size());
  const int n = m.n(), nx = m.nx();
  m.model.dynamics(m.data, x, u, f);  // factorises M_eff
  const auto& factor = m.model.effective_mass_factor(m.data);
  if (!factor.ok()) {
    adjoint.setConstant(nx, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  if (m.jerk) {
    // fx' lam = kinematic rows' part - (dR_nl/dm)' mu, by one reverse sweep.
    m.a = f.tail(n);
    m.mu = lam.tail(n);
    factor.solve_in_place(m.mu);
    m.jerk->gradient(x, m.a, m.mu, m.residual_gradient);
    adjoint = -m.residual_gradient;
    adjoint.segment(n, 2 * n) += lam.head(2 * n);  // dq/dt = dq, d(dq)/dt = ddq
    return;
  }
  m.a = f.segment(n, n);
  m.mu = lam.segment(n, n);
  factor.solve_in_place(m.mu);
  // d(mu' R_nl)/dz over the rows of a: R_nl = ID(q, dq, a) + J a (+ the static form's back-emf).
  m.inverse_dynamics_gradient();
  adjoint.setZero(nx);
  adjoint.head(n) = -m.g_q;
  adjoint.segment(n, n) = lam.head(n) - m.g_dq;  // dq/dt = dq contributes lam_q
  if (m.model.form() == ArmStateForm::torque) return;
  for (int j = 0; j < n; ++j) {
    if (m.model.form() == ArmStateForm::voltage_static) {
      adjoint[n + j] -= m.static_damping(j) * m.mu[j];
    } else {  // current form: a = M_eff^-1 (N Kt i - R_nl), and the current rows
      const auto [by_dq, by_i] = m.current_rates(j);
      const double lam_i = lam[2 * n + j];
      adjoint[2 * n + j] += m.gain[j] * m.mu[j] + by_i * lam_i;
      adjoint[n + j] += by_dq * lam_i;
    }
  }
}

void ArmDerivatives::input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu) {
  Impl& m = *impl_;
  if (m.planar) return m.planar->input_matrix(x, fu);
  check::size("ArmDerivatives x", m.nx(), x.size());
  const int n = m.n();
  if (m.model.linear_in_current()) {
    fu = m.current_input;
    return;
  }
  fu.setZero(m.nx(), m.nu());
  // B = M_eff(q)^-1 diag(gain) depends on q alone: no bias forces, so no Newton-Euler pass.
  m.data.q = x.head(n);
  const auto& factor = m.model.factor_effective_mass(m.data, m.data.q);
  if (!factor.ok()) {
    fu.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  for (int j = 0; j < n; ++j) fu(m.a_row() + j, j) = m.gain[j];
  factor.solve_columns_in_place(&fu(m.a_row(), 0), n, fu.outerStride());
}

void ArmDerivatives::lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                        const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                                        Eigen::MatrixXd& hessian) {
  Eigen::VectorXd f;
  Eigen::MatrixXd fx, fu;
  second_order(x, u, lam, f, fx, fu, gradient, hessian);
}

void ArmDerivatives::second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                  const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                                  Eigen::MatrixXd& fx, Eigen::MatrixXd& fu,
                                  Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) {
  Impl& m = *impl_;
  if (m.planar) return m.planar->second_order(x, u, lam, f, fx, fu, gradient, hessian);
  check::size("ArmDerivatives lam", m.nx(), lam.size());
  jacobians(x, u, f, fx, fu);
  const int n = m.n(), nx = m.nx(), nu = m.nu(), nm = m.nm(), nz = nx + nu;
  gradient.resize(nz);
  // Written per segment: products inside a comma initializer go through heap temporaries.
  gradient.head(nx).noalias() = fx.transpose() * lam;
  gradient.tail(nu).noalias() = fu.transpose() * lam;

  // mu = M_eff^-1 lam_a, then the Hessian W of phi(w) = mu' R_nl(w) over w = (m, a).
  const int a_row = m.a_row();
  m.mu = lam.segment(a_row, n);
  m.model.effective_mass_factor(m.data).solve_in_place(m.mu);
  if (m.jerk) {
    m.jerk->hessian(m.mu, m.W);  // at the point of jacobians()' residual Jacobian
  } else {
    // R_nl = ID + terms linear in (dq, a); jacobians() left the tangents of ID at (q, dq, a).
    m.inverse_dynamics_hessian_at_tangent();
  }
  m.lagrangian_hessian(m.W, m.A, m.WA, hessian, nm, n, nz);
}

}  // namespace mintime::models
