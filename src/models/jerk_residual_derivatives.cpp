#include "jerk_residual_derivatives.hpp"

namespace mintime::models::detail {
namespace {

RateScalar seeded(double value, double rate) {
  RateScalar s;
  s.value() = value;
  s.derivatives()[0] = rate;
  return s;
}

double rate(const RateScalar& s) {
  return s.derivatives()[0];
}

}  // namespace

JerkResidualDerivatives::JerkResidualDerivatives(const ArmDynamics& model)
    : chain_(model.chain().cast<RateScalar>()), data_(chain_) {
  const int n = model.dof();
  rho_.resize(n);
  damping_.resize(n);
  rotor_.resize(n);
  for (int j = 0; j < n; ++j) {
    const DcMotor& motor = model.motors()[j];
    rho_[j] = motor.resistance / motor.inductance;
    damping_[j] = motor.joint_torque_per_amp() * motor.joint_back_emf() / motor.inductance;
    rotor_[j] = model.joint_rotor_inertia(j);
  }
  q_.resize(n);
  dq_.resize(n);
  ddq_.resize(n);
  mu_.resize(n);
}

// The passes are flattened: GCC's inliner leaves most of Eigen AutoDiff's expression-template
// operators in these recursions as calls, which made them about seven times slower.
// docs/derivations/jerk_form_derivatives.md derives them.

void JerkResidualDerivatives::seed_motion(const Eigen::Ref<const Eigen::VectorXd>& m,
                                          const Eigen::VectorXd& a) {
  const int n = chain_.dof();
  for (int j = 0; j < n; ++j) {
    q_[j] = seeded(m[j], m[n + j]);
    dq_[j] = seeded(m[n + j], m[2 * n + j]);
    ddq_[j] = seeded(m[2 * n + j], a[j]);
  }
}

// With m = (q, dq, ddq), its rate m_dot = (dq, ddq, a) and D = dID/dm = [dID/dq | dID/d dq | M],
//   R_nl = D m_dot + J a + rho (ID + J ddq) + damping dq,
//   dR_nl/dm = D_dot + D K + rho D + diag(damping) [dq] + diag(rho J) [ddq],
// D_dot the rate of D along m_dot (the AD derivative with m seeded by m_dot) and K = d m_dot/dm, so
// that D K = [0 | dID/dq | dID/d dq].
[[gnu::flatten]] void JerkResidualDerivatives::jacobian(const Eigen::Ref<const Eigen::VectorXd>& m,
                                                        const Eigen::VectorXd& a,
                                                        Eigen::MatrixXd& jacobian) {
  const int n = chain_.dof();
  seed_motion(m, a);
  inverse_dynamics_derivatives(chain_, data_, tangents_, q_, dq_, ddq_, dtau_dq_, dtau_dv_);
  composite_rigid_body_pass(chain_, data_);  // M and M_dot, on the transforms just computed
  const auto& M = data_.M;
  jacobian.resize(n, 3 * n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double by_q = dtau_dq_(r, c).value(), by_dq = dtau_dv_(r, c).value();
      jacobian(r, c) = rate(dtau_dq_(r, c)) + rho_[r] * by_q;
      jacobian(r, n + c) = rate(dtau_dv_(r, c)) + by_q + rho_[r] * by_dq;
      jacobian(r, 2 * n + c) = rate(M(r, c)) + by_dq + rho_[r] * M(r, c).value();
    }
    jacobian(r, n + r) += damping_[r];
    jacobian(r, 2 * n + r) += rho_[r] * rotor_[r];
  }
}

// With g = D' mu the gradient of mu' ID and H its Hessian over m,
//   d(mu' R_nl)/dm = H m_dot + K' g + g_rho + diag(damping) mu [dq] + diag(rho J) mu [ddq],
// g_rho that of (rho mu)' ID and K' g = (0, g_q, g_dq). g is linear in mu, so seeding m with m_dot
// and mu with rho mu makes the rate of the one sweep's g equal H m_dot + g_rho.
[[gnu::flatten]] void JerkResidualDerivatives::gradient(const Eigen::Ref<const Eigen::VectorXd>& m,
                                                        const Eigen::VectorXd& a,
                                                        const Eigen::VectorXd& mu,
                                                        Eigen::VectorXd& gradient) {
  const int n = chain_.dof();
  seed_motion(m, a);
  for (int j = 0; j < n; ++j) mu_[j] = seeded(mu[j], rho_[j] * mu[j]);
  inverse_dynamics_gradient(chain_, data_, adjoints_, q_, dq_, ddq_, mu_, g_q_, g_dq_, g_ddq_);
  gradient.resize(3 * n);
  for (int j = 0; j < n; ++j) {
    gradient[j] = rate(g_q_[j]);
    gradient[n + j] = rate(g_dq_[j]) + g_q_[j].value() + damping_[j] * mu[j];
    gradient[2 * n + j] = rate(g_ddq_[j]) + g_dq_[j].value() + rho_[j] * rotor_[j] * mu[j];
  }
}

// With H the Hessian of mu' ID over m, H_dot its rate along m_dot and H_rho that of (rho mu)' ID,
//   W_mm = H_dot + H K + (H K)' + H_rho,  W_ma = H[:, ddq],  W_aa = 0.
// H is linear in mu, so seeding mu with the rate rho mu makes the one pass's rate H_dot + H_rho.
[[gnu::flatten]] void JerkResidualDerivatives::hessian(const Eigen::VectorXd& mu,
                                                       Eigen::MatrixXd& hessian) {
  const int n = chain_.dof(), nm = 3 * n;
  for (int j = 0; j < n; ++j) mu_[j] = seeded(mu[j], rho_[j] * mu[j]);
  inverse_dynamics_hessian(chain_, data_, tangents_, adjoints_, dq_, mu_, hessian_);
  hessian.setZero(nm + n, nm + n);
  for (int c = 0; c < nm; ++c)
    for (int r = 0; r < nm; ++r) hessian(r, c) = rate(hessian_(r, c));
  // H K = [0 | H[:, q] | H[:, dq]]: the q and dq columns of H, moved one block right.
  for (int c = 0; c < 2 * n; ++c) {
    for (int r = 0; r < nm; ++r) {
      const double h = hessian_(r, c).value();
      hessian(r, n + c) += h;
      hessian(n + c, r) += h;
    }
  }
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < nm; ++r) {
      hessian(r, nm + c) = hessian(nm + c, r) = hessian_(r, 2 * n + c).value();
    }
  }
}

}  // namespace mintime::models::detail
