#pragma once

// State-space models of a serial arm for the solvers: x' = f(x, u) with torque or motor-voltage
// inputs, generic in the scalar so that derivatives come from automatic differentiation.

#include <type_traits>
#include <vector>

#include "mintime/core/error.hpp"
#include "mintime/models/dc_motor.hpp"
#include "mintime/models/serial_chain_algorithms.hpp"

namespace mintime::models {

enum class ArmStateForm {
  torque,           ///< x = (q, dq), u = joint torques, bounds from the chain's effort limits
  voltage_current,  ///< x = (q, dq, i), u = motor voltages (needs L > 0)
  voltage_jerk,     ///< x = (q, dq, ddq), u = voltages: paper 001's third-order form (needs L > 0)
  voltage_static,   ///< x = (q, dq), u = voltages, inductance neglected: i = (u - N Ke dq)/R
};

/// The arm as a control system. Motor dynamics (paper 001, eqs 3-4, 9), per joint j:
///   tau_j = N_j Kt_j i_j = [M(q) ddq + C(q, dq) dq + g(q)]_j + J_j ddq_j,
///   L_j di_j/dt = u_j - R_j i_j - N_j Ke_j dq_j,
/// with J_j = N_j^2 I_m,j when the reflected rotor inertia is included (the rotor's spin caused by
/// the links carrying it is neglected, as usual for high gear ratios) and 0 otherwise.
/// The jerk form differentiates the torque balance: M_eff dddq = N Kt di/dt - d/dt(tau)|_{ddq
/// const}, the last term from inverse_dynamics_rate (the derivative of inverse dynamics along (dq,
/// ddq)).
template <class S>
class ArmDynamicsTpl {
 public:
  using Scalar = S;
  using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

  struct Data {
    explicit Data(const ArmDynamicsTpl& model)
        : chain(model.chain_),
          M(model.dof(), model.dof()),
          cholesky(model.dof()),
          q(model.dof()),
          dq(model.dof()),
          ddq(model.dof()),
          zero(VectorX::Zero(model.dof())),
          tau(model.dof()),
          rhs(model.dof()) {}
    SerialChainData<S> chain;
    MatrixX M;
    SmallCholesky<S> cholesky;
    VectorX q, dq, ddq, zero, tau, rhs;  // scratch, sized once
    /// The model and q that M and cholesky belong to (double only: an AD scalar's value can
    /// repeat with other derivatives). A solver asks for f and B = M^-1 G at the same point, and
    /// M(q) costs a composite-rigid-body pass and a factorisation each time.
    const void* factored_by = nullptr;
    VectorX factored_q;
    bool factor_ok = false;
  };

  ArmDynamicsTpl(SerialChainTpl<S> chain, std::vector<DcMotor> motors, ArmStateForm form,
                 bool reflected_rotor_inertia = true)
      : chain_(std::move(chain)),
        motors_(std::move(motors)),
        form_(form),
        reflected_(reflected_rotor_inertia) {
    const int n = chain_.dof();
    if (form_ == ArmStateForm::torque) {
      if (!motors_.empty()) {
        check::size("ArmDynamics motors", n, static_cast<long>(motors_.size()));
        for (int j = 0; j < n; ++j) motors_[j].validate("motor " + std::to_string(j + 1));
      }
      lower_ = -chain_.limits.effort;
      upper_ = chain_.limits.effort;
    } else {
      check::size("ArmDynamics motors (one per joint)", n, static_cast<long>(motors_.size()));
      lower_.resize(n);
      upper_.resize(n);
      for (int j = 0; j < n; ++j) {
        const std::string name = "motor " + std::to_string(j + 1);
        motors_[j].validate(name);
        if (form_ != ArmStateForm::voltage_static && !(motors_[j].inductance > 0.0))
          throw InvalidArgument(name +
                                ".inductance (L): expected > 0 for the current and jerk "
                                "forms; use ArmStateForm::voltage_static for L = 0");
        lower_[j] = motors_[j].voltage_min;
        upper_[j] = motors_[j].voltage_max;
      }
    }
  }

  int dof() const { return chain_.dof(); }
  int state_dim() const {
    return (form_ == ArmStateForm::voltage_current || form_ == ArmStateForm::voltage_jerk ? 3 : 2) *
           dof();
  }
  int control_dim() const { return dof(); }
  ArmStateForm form() const { return form_; }
  bool reflected_rotor_inertia() const { return reflected_; }
  const SerialChainTpl<S>& chain() const { return chain_; }
  const std::vector<DcMotor>& motors() const { return motors_; }
  const Eigen::VectorXd& control_lower() const { return lower_; }
  const Eigen::VectorXd& control_upper() const { return upper_; }

  /// Reflected rotor inertia added to joint j's diagonal [kg m^2].
  double joint_rotor_inertia(int j) const {
    return reflected_ && !motors_.empty() ? motors_[j].reflected_inertia() : 0.0;
  }

  /// dx/dt = f(x, u). For double no allocation happens once dx has its size.
  void dynamics(Data& data, const VectorX& x, const VectorX& u, VectorX& dx) const {
    const int n = dof();
    check::size("ArmDynamics x", state_dim(), x.size());
    check::size("ArmDynamics u", control_dim(), u.size());
    dx.resize(state_dim());
    data.q = x.head(n);
    data.dq = x.segment(n, n);
    dx.head(n) = data.dq;
    if (form_ == ArmStateForm::voltage_jerk) {
      data.ddq = x.tail(n);
      dx.segment(n, n) = data.ddq;
      inverse_dynamics_rate(chain_, data.chain, data.q, data.dq, data.ddq);
      for (int j = 0; j < n; ++j) {
        const DcMotor& m = motors_[j];
        const S tau = data.chain.tau[j] + S(joint_rotor_inertia(j)) * data.ddq[j];
        const S current = tau / S(m.joint_torque_per_amp());
        const S di = (u[j] - S(m.resistance) * current - S(m.joint_back_emf()) * data.dq[j]) /
                     S(m.inductance);
        data.rhs[j] = S(m.joint_torque_per_amp()) * di - data.chain.tau_rate[j];
      }
      solve_effective(data);
      dx.tail(n) = data.rhs;
      return;
    }
    drive_torques(x, u, data.tau, dx);
    // M_eff ddq = tau - C dq - g
    data.rhs = data.tau - inverse_dynamics(chain_, data.chain, data.q, data.dq, data.zero);
    solve_effective(data);
    dx.segment(n, n) = data.rhs;
  }

  /// The joint torques the drives exert at (x, u) in the torque, current and static forms; in the
  /// current form also di/dt, into dx's last n rows (dx has its size).
  void drive_torques(const VectorX& x, const VectorX& u, VectorX& tau, VectorX& dx) const {
    const int n = dof();
    switch (form_) {
      case ArmStateForm::torque:
        tau = u;
        return;
      case ArmStateForm::voltage_static:
        for (int j = 0; j < n; ++j) {
          const DcMotor& m = motors_[j];
          tau[j] = S(m.joint_torque_per_amp() / m.resistance) *
                   (u[j] - S(m.joint_back_emf()) * x[n + j]);
        }
        return;
      case ArmStateForm::voltage_current:
        for (int j = 0; j < n; ++j) {
          const DcMotor& m = motors_[j];
          const S current = x[2 * n + j];
          tau[j] = S(m.joint_torque_per_amp()) * current;
          dx[2 * n + j] = (u[j] - S(m.resistance) * current - S(m.joint_back_emf()) * x[n + j]) /
                          S(m.inductance);
        }
        return;
      case ArmStateForm::voltage_jerk:
        break;
    }
    throw InvalidArgument("ArmDynamics::drive_torques: the jerk form has no torque balance");
  }

  /// The implicit block of f: the highest derivative a (ddq, or dddq in the jerk form) solves
  ///   R(x, u, a) = R_nl(m, a) - B v = 0,   dR/da = M_eff(q),
  /// where m = (q, dq) or (q, dq, ddq) is the "mechanical" part of the state, v the variables
  /// that enter linearly (u, or the currents in the current form) and B = diag(input_gain()).
  /// R_nl: ID_eff(q, dq, a) (+ N Kt N Ke / R dq in the static form); jerk form:
  /// d/dt ID_eff along (dq, ddq, a) + R/L ID_eff(q, dq, ddq) + N Kt N Ke / L dq.
  int mechanical_dim() const { return (form_ == ArmStateForm::voltage_jerk ? 3 : 2) * dof(); }
  bool linear_in_current() const { return form_ == ArmStateForm::voltage_current; }
  Eigen::VectorXd input_gain() const {
    Eigen::VectorXd b(dof());
    for (int j = 0; j < dof(); ++j) {
      const DcMotor* m = motors_.empty() ? nullptr : &motors_[j];
      switch (form_) {
        case ArmStateForm::torque:
          b[j] = 1.0;
          break;
        case ArmStateForm::voltage_static:
          b[j] = m->joint_torque_per_amp() / m->resistance;
          break;
        case ArmStateForm::voltage_current:
          b[j] = m->joint_torque_per_amp();
          break;
        case ArmStateForm::voltage_jerk:
          b[j] = m->joint_torque_per_amp() / m->inductance;
          break;
      }
    }
    return b;
  }
  void implicit_residual(Data& data, const VectorX& m, const VectorX& a, VectorX& R) const {
    const int n = dof();
    data.q = m.head(n);
    data.dq = m.segment(n, n);
    R.resize(n);
    if (form_ == ArmStateForm::voltage_jerk) {
      data.ddq = m.tail(n);
      inverse_dynamics_rate(chain_, data.chain, data.q, data.dq, data.ddq, true, &a);
      for (int j = 0; j < n; ++j) {
        const DcMotor& mo = motors_[j];
        const S J(joint_rotor_inertia(j));
        R[j] = data.chain.tau_rate[j] + J * a[j] +
               S(mo.resistance / mo.inductance) * (data.chain.tau[j] + J * data.ddq[j]) +
               S(mo.joint_torque_per_amp() * mo.joint_back_emf() / mo.inductance) * data.dq[j];
      }
      return;
    }
    R = inverse_dynamics(chain_, data.chain, data.q, data.dq, a);
    for (int j = 0; j < n; ++j) {
      R[j] += S(joint_rotor_inertia(j)) * a[j];
      if (form_ == ArmStateForm::voltage_static)
        R[j] += S(motors_[j].static_damping()) * data.dq[j];
    }
  }
  /// The Cholesky factor of M_eff from the last dynamics() or factor_effective_mass() call.
  const SmallCholesky<S>& effective_mass_factor(const Data& data) const { return data.cholesky; }
  /// Factorises M_eff(q) alone (kinematics and the composite-rigid-body pass), for callers that
  /// need no bias forces; check ok() on the result.
  const SmallCholesky<S>& factor_effective_mass(Data& data, const VectorX& q) const {
    update_kinematics(chain_, data.chain, q);
    compute_effective_mass_factor(data, q);
    return data.cholesky;
  }

  /// Motor currents implied by a state (for the voltage forms) [A].
  VectorX currents(Data& data, const VectorX& x, const VectorX& u) const {
    const int n = dof();
    VectorX i(n);
    const VectorX q = x.head(n), dq = x.segment(n, n);
    switch (form_) {
      case ArmStateForm::voltage_current:
        return x.tail(n);
      case ArmStateForm::voltage_static:
        for (int j = 0; j < n; ++j)
          i[j] = (u[j] - S(motors_[j].joint_back_emf()) * dq[j]) / S(motors_[j].resistance);
        return i;
      case ArmStateForm::voltage_jerk: {
        const VectorX ddq = x.tail(n);
        const VectorX& tau = inverse_dynamics(chain_, data.chain, q, dq, ddq);
        for (int j = 0; j < n; ++j)
          i[j] =
              (tau[j] + S(joint_rotor_inertia(j)) * ddq[j]) / S(motors_[j].joint_torque_per_amp());
        return i;
      }
      case ArmStateForm::torque:
        break;
    }
    throw InvalidArgument("ArmDynamics::currents: the torque form has no motor currents");
  }

  template <class T>
  ArmDynamicsTpl<T> cast() const {
    return ArmDynamicsTpl<T>(chain_.template cast<T>(), motors_, form_, reflected_);
  }

 private:
  template <class T>
  friend class ArmDynamicsTpl;

  /// data.rhs <- M_eff(q)^-1 data.rhs (NaN when M_eff is not positive definite). Every caller has
  /// just run a Newton-Euler pass at data.q, so the joint transforms are reused, not recomputed.
  void solve_effective(Data& data) const {
    if (!compute_effective_mass_factor(data, data.q)) {
      data.rhs.setConstant(S(std::numeric_limits<double>::quiet_NaN()));
      return;
    }
    data.cholesky.solve_in_place(data.rhs);
  }
  /// data.cholesky <- chol(M(q) + diag(J)), with the joint transforms of q already in data; kept
  /// from the last call when that was at the same q.
  bool compute_effective_mass_factor(Data& data, const VectorX& q) const {
    constexpr bool cacheable = std::is_same_v<S, double>;
    if constexpr (cacheable)
      if (data.factored_by == this && data.factored_q == q) return data.factor_ok;
    detail::composite_rigid_body_pass(chain_, data.chain);
    data.M = data.chain.M;
    for (int j = 0; j < dof(); ++j) data.M(j, j) += S(joint_rotor_inertia(j));
    data.factor_ok = data.cholesky.compute(data.M);
    if constexpr (cacheable) {
      data.factored_q = q;
      data.factored_by = this;
    }
    return data.factor_ok;
  }

  SerialChainTpl<S> chain_;
  std::vector<DcMotor> motors_;
  ArmStateForm form_;
  bool reflected_;
  Eigen::VectorXd lower_, upper_;
};

using ArmDynamics = ArmDynamicsTpl<double>;

}  // namespace mintime::models
