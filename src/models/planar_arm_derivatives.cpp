#include "planar_arm_derivatives.hpp"

#include <cmath>
#include <limits>

#include "mintime/core/error.hpp"

namespace mintime::models::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

PlanarArmDerivatives::PlanarArmDerivatives(const ArmDynamics& model,
                                           const PlanarTwoLink& closed_form)
    : closed_(closed_form),
      form_(model.form()),
      current_(model.linear_in_current()),
      nx_(model.state_dim()) {
  if (model.dof() != 2 || form_ == ArmStateForm::voltage_jerk)
    throw InvalidArgument(
        "PlanarArmDerivatives: a two-joint arm in the torque, static or current form");
  const Eigen::VectorXd gain = model.input_gain();
  for (int j = 0; j < 2; ++j) {
    Drive& d = drive_[j];
    d.rotor_inertia = model.joint_rotor_inertia(j);
    d.gain = gain[j];
    if (form_ == ArmStateForm::torque) continue;
    const DcMotor& motor = model.motors()[j];
    d.resistance = motor.resistance;
    d.back_emf = motor.joint_back_emf();
    d.inductance = motor.inductance;
    d.static_damping = motor.static_damping();
    if (current_) {
      d.rate_by_dq = -motor.joint_back_emf() / motor.inductance;
      d.rate_by_current = -motor.resistance / motor.inductance;
      d.input_rate = 1.0 / motor.inductance;
    }
  }
}

bool PlanarArmDerivatives::factor_at(const Eigen::Vector2d& q) {
  MassFactor& m = factor_;
  if (m.q == q) return m.ok;  // never for a NaN
  if (!q.allFinite()) {
    // Without gravity the closed form never reads q1: a NaN there would pass unnoticed.
    m.q = q;
    return m.ok = false;
  }
  m.q = q;
  m.configuration = closed_.at(q);
  Eigen::Matrix2d M = closed_.mass_matrix(m.configuration);
  M(0, 0) += drive_[0].rotor_inertia;
  M(1, 1) += drive_[1].rotor_inertia;
  // M^-1 in closed form: one division off the chain from each point's state to its rates, and
  // solves that are two independent dot products.
  m.ok = false;
  const double det = M(0, 0) * M(1, 1) - M(1, 0) * M(1, 0);
  if (!(M(0, 0) > 0.0) || !(det > 0.0)) return false;
  const double r = 1.0 / det;
  if (!std::isfinite(r)) return false;  // det subnormal: M far outside any arm's scale
  m.i00 = M(1, 1) * r;
  m.i10 = -M(1, 0) * r;
  m.i11 = M(0, 0) * r;
  return m.ok = true;
}

void PlanarArmDerivatives::solve(double* b) const {
  const MassFactor& m = factor_;
  const double b0 = b[0], b1 = b[1];
  b[0] = m.i00 * b0 + m.i10 * b1;
  b[1] = m.i10 * b0 + m.i11 * b1;
}

bool PlanarArmDerivatives::evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                    Eigen::VectorXd& f) {
  check::size("ArmDerivatives x", nx_, x.size());
  check::size("ArmDerivatives u", 2, u.size());
  f.resize(nx_);
  const Eigen::Vector2d q(x[0], x[1]), dq(x[2], x[3]);
  f[0] = dq[0];
  f[1] = dq[1];
  Eigen::Vector2d tau;
  for (int j = 0; j < 2; ++j) {
    const Drive& d = drive_[j];
    switch (form_) {
      case ArmStateForm::torque:
        tau[j] = u[j];
        break;
      case ArmStateForm::voltage_static:
        tau[j] = d.gain * (u[j] - d.back_emf * dq[j]);
        break;
      default: {  // current
        const double current = x[4 + j];
        tau[j] = d.gain * current;  // gain = N Kt
        f[4 + j] = (u[j] - d.resistance * current - d.back_emf * dq[j]) / d.inductance;
      }
    }
  }
  if (!factor_at(q)) {
    f[2] = f[3] = a_[0] = a_[1] = kNaN;
    return false;
  }
  a_ = tau - closed_.inverse_dynamics(factor_.configuration, dq, Eigen::Vector2d::Zero());
  solve(a_.data());
  f[2] = a_[0];
  f[3] = a_[1];
  return true;
}

void PlanarArmDerivatives::implicit_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                             Eigen::VectorXd& f) {
  if (!evaluate(x, u, f)) {
    A_.setConstant(kNaN);
    return;
  }
  // R_nl = ID(q, dq, a) + J a (+ N Kt N Ke / R dq for L = 0): A = -M_eff^-1 dR/dz.
  Eigen::Matrix2d Dq, Ddq;
  closed_.tangent(factor_.configuration, Eigen::Vector2d(x[2], x[3]), a_, Dq, Ddq);
  A_.setZero();
  A_.leftCols<2>() = -Dq;
  A_.middleCols<2>(2) = -Ddq;
  for (int j = 0; j < 2; ++j) {
    if (form_ == ArmStateForm::voltage_static) A_(j, 2 + j) -= drive_[j].static_damping;
    A_(j, linear_index(j)) = drive_[j].gain;
  }
  for (int c = 0; c < 4; ++c) solve(&A_(0, c));
  for (int j = 0; j < 2; ++j) solve(&A_(0, linear_index(j)));
}

void PlanarArmDerivatives::value(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                 Eigen::VectorXd& f) {
  evaluate(x, u, f);
}

void PlanarArmDerivatives::jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                     Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) {
  implicit_jacobian(x, u, f);
  fx.setZero(nx_, nx_);
  fu.setZero(nx_, 2);
  fx(0, 2) = fx(1, 3) = 1.0;  // dq/dt = dq
  for (int c = 0; c < nx_; ++c) {
    fx(2, c) = A_(0, c);
    fx(3, c) = A_(1, c);
  }
  for (int j = 0; j < 2; ++j) {
    fu(2, j) = A_(0, nx_ + j);
    fu(3, j) = A_(1, nx_ + j);
  }
  if (!current_) return;
  for (int j = 0; j < 2; ++j) {
    fx(4 + j, 2 + j) = drive_[j].rate_by_dq;
    fx(4 + j, 4 + j) = drive_[j].rate_by_current;
    fu(4 + j, j) = drive_[j].input_rate;
  }
}

void PlanarArmDerivatives::value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                             const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                                             Eigen::VectorXd& adjoint) {
  check::size("ArmDerivatives lam", nx_, lam.size());
  if (!evaluate(x, u, f)) {
    adjoint.setConstant(nx_, kNaN);
    return;
  }
  // fx' lam = the kinematic rows' lam_q - d(mu' R_nl)/dz, mu = M_eff^-1 lam_a.
  Eigen::Vector2d mu(lam[2], lam[3]);
  solve(mu.data());
  Eigen::Matrix2d Dq, Ddq;
  closed_.tangent(factor_.configuration, Eigen::Vector2d(x[2], x[3]), a_, Dq, Ddq);
  const Eigen::Vector2d g_q = Dq.transpose() * mu, g_dq = Ddq.transpose() * mu;
  adjoint.resize(nx_);
  for (int j = 0; j < 2; ++j) {
    adjoint[j] = -g_q[j];
    adjoint[2 + j] = lam[j] - g_dq[j];
  }
  for (int j = 0; j < 2; ++j) {
    const Drive& d = drive_[j];
    if (form_ == ArmStateForm::voltage_static) {
      adjoint[2 + j] -= d.static_damping * mu[j];
    } else if (current_) {  // a = M_eff^-1 (N Kt i - R_nl), and the current rows
      const double lam_i = lam[4 + j];
      // 0 + (...): the general path's zeroed entry plus the sum, so that -0 comes out +0 alike.
      adjoint[4 + j] = 0.0 + (d.gain * mu[j] + d.rate_by_current * lam_i);
      adjoint[2 + j] += d.rate_by_dq * lam_i;
    }
  }
}

void PlanarArmDerivatives::input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu) {
  check::size("ArmDerivatives x", nx_, x.size());
  fu.setZero(nx_, 2);
  if (current_) {
    for (int j = 0; j < 2; ++j) fu(4 + j, j) = drive_[j].input_rate;
    return;
  }
  // B = M_eff(q)^-1 diag(gain) depends on q alone.
  if (!factor_at(Eigen::Vector2d(x[0], x[1]))) {
    fu.setConstant(kNaN);
    return;
  }
  for (int j = 0; j < 2; ++j) {
    double column[2] = {0.0, 0.0};
    column[j] = drive_[j].gain;
    solve(column);
    fu(2, j) = column[0];
    fu(3, j) = column[1];
  }
}

void PlanarArmDerivatives::second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                        const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                                        Eigen::MatrixXd& fx, Eigen::MatrixXd& fu,
                                        Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) {
  check::size("ArmDerivatives lam", nx_, lam.size());
  jacobians(x, u, f, fx, fu);
  const int nz = nx_ + 2;
  // [fx fu]' lam from fx's and fu's few nonzeros: the kinematic rows' ones, the acceleration rows
  // (A) and the current rows' rates.
  gradient.resize(nz);
  for (int c = 0; c < nz; ++c) gradient[c] = lam[2] * A_(0, c) + lam[3] * A_(1, c);
  gradient[2] += lam[0];
  gradient[3] += lam[1];
  if (current_) {
    for (int j = 0; j < 2; ++j) {
      const double lam_i = lam[4 + j];
      gradient[2 + j] += drive_[j].rate_by_dq * lam_i;
      gradient[4 + j] += drive_[j].rate_by_current * lam_i;
      gradient[nx_ + j] += drive_[j].input_rate * lam_i;
    }
  }

  if (!factor_.ok) {
    hessian.setConstant(nz, nz, kNaN);
    return;
  }
  // hessian = -P' W P, W the Hessian of mu' R_nl over w = (q, dq, a), P = dw/dz = [E; A]: the
  // general path's lagrangian_hessian, its products written out.
  Eigen::Vector2d mu(lam[2], lam[3]);
  solve(mu.data());
  Eigen::Matrix<double, 6, 6> W;
  closed_.hessian(factor_.configuration, Eigen::Vector2d(x[2], x[3]), a_, mu, W);
  for (int i = 0; i < 4; ++i)
    for (int j = 4; j < 6; ++j) W(i, j) = 0.5 * (W(i, j) + W(j, i));
  hessian.setZero(nz, nz);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 4; ++i) hessian(i, k) = -0.5 * (W(i, k) + W(k, i));
  Eigen::Matrix<double, 4, 8> WA;
  for (int c = 0; c < nz; ++c)
    for (int i = 0; i < 4; ++i) WA(i, c) = W(i, 4) * A_(0, c) + W(i, 5) * A_(1, c);
  for (int c = 0; c < nz; ++c)
    for (int i = 0; i < 4; ++i) hessian(i, c) -= WA(i, c);
  for (int i = 0; i < 4; ++i)
    for (int r = 0; r < nz; ++r) hessian(r, i) -= WA(i, r);
}

}  // namespace mintime::models::detail
