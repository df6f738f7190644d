#include "mintime/models/arm_derivatives.hpp"

#include <memory>
#include <unsupported/Eigen/AutoDiff>

namespace mintime::models {
namespace {

constexpr int kMaxFirst = 40;   // mechanical state directions for Jacobians
constexpr int kMaxSecond = 28;  // (mechanical state, a) directions for Hessians

using First = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFirst, 1>>;
using SecondInner =
    Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSecond, 1>>;
using Second =
    Eigen::AutoDiffScalar<Eigen::Matrix<SecondInner, Eigen::Dynamic, 1, 0, kMaxSecond, 1>>;

template <class AD>
AD variable(double value, int directions, int index) {
  AD a;
  a.value() = value;
  a.derivatives() = AD::DerType::Unit(directions, index);
  return a;
}

template <class AD>
AD constant(double value, int directions) {
  AD a;
  a.value() = value;
  a.derivatives() = AD::DerType::Zero(directions);
  return a;
}

}  // namespace

struct ArmDerivatives::Impl {
  ArmDynamics model;
  ArmDynamics::Data data;
  ArmDynamicsTpl<First> first;
  ArmDynamicsTpl<First>::Data first_data;
  ArmDynamicsTpl<Second> second;
  ArmDynamicsTpl<Second>::Data second_data;
  Eigen::VectorXd gain;  // B
  Eigen::MatrixXd A;     // da/dz, n x (nx + nu)
  Eigen::VectorXd f;

  explicit Impl(ArmDynamics m)
      : model(std::move(m)),
        data(model),
        first(model.cast<First>()),
        first_data(first),
        second(model.cast<Second>()),
        second_data(second),
        gain(model.input_gain()) {
    if (model.mechanical_dim() > kMaxFirst || model.mechanical_dim() + model.dof() > kMaxSecond)
      throw InvalidArgument("ArmDerivatives: " + std::to_string(model.dof()) +
                            " joints exceed the derivative capacity");
  }

  int n() const { return model.dof(); }
  int nx() const { return model.state_dim(); }
  int nu() const { return model.control_dim(); }
  int nm() const { return model.mechanical_dim(); }
  /// First row of f's implicit block a: ddq (rows n..2n) or, in the jerk form, dddq (2n..3n).
  int a_row() const { return model.form() == ArmStateForm::voltage_jerk ? 2 * n() : n(); }

  /// Index in z = (x, u) of the variable that enters R linearly for joint j.
  int linear_index(int j) const { return model.linear_in_current() ? 2 * n() + j : nx() + j; }

  /// f at (x, u), and A = da/dz (leaves M_eff factorised in data).
  void implicit_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    model.dynamics(data, x, u, f);
    const int n = this->n(), nm = this->nm(), nz = nx() + nu();
    const Eigen::VectorXd a = f.segment(a_row(), n);
    Eigen::Matrix<First, Eigen::Dynamic, 1> m(nm), as(n), R;
    for (int i = 0; i < nm; ++i) m[i] = variable<First>(x[i], nm, i);
    for (int j = 0; j < n; ++j) as[j] = constant<First>(a[j], nm);
    first.implicit_residual(first_data, m, as, R);
    A.setZero(n, nz);
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < nm; ++c)
        A(r, c) = -(R[r].derivatives().size() ? R[r].derivatives()[c] : 0.0);
      A(r, linear_index(r)) = gain[r];
    }
    const auto& factor = model.effective_mass_factor(data);
    if (!factor.ok()) {
      A.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    Eigen::VectorXd column(n);
    for (int c = 0; c < nz; ++c) {
      column = A.col(c);
      factor.solve_in_place(column);
      A.col(c) = column;
    }
  }
};

ArmDerivatives::ArmDerivatives(ArmDynamics model)
    : impl_(std::make_unique<Impl>(std::move(model))) {}
ArmDerivatives::~ArmDerivatives() = default;
ArmDerivatives::ArmDerivatives(ArmDerivatives&&) noexcept = default;
ArmDerivatives& ArmDerivatives::operator=(ArmDerivatives&&) noexcept = default;

const ArmDynamics& ArmDerivatives::model() const {
  return impl_->model;
}
int ArmDerivatives::state_dim() const {
  return impl_->nx();
}
int ArmDerivatives::control_dim() const {
  return impl_->nu();
}

void ArmDerivatives::value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) {
  impl_->model.dynamics(impl_->data, x, u, f);
}

void ArmDerivatives::jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                               Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) {
  Impl& m = *impl_;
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
  // The implicit block: a is the acceleration (rows n..2n) or the jerk (rows 2n..3n).
  fx.middleRows(a_row, n) = m.A.leftCols(nx);
  fu.middleRows(a_row, n) = m.A.rightCols(m.nu());
  if (m.model.form() == ArmStateForm::voltage_current) {
    for (int j = 0; j < n; ++j) {  // L di/dt = u - R i - N Ke dq
      const DcMotor& motor = m.model.motors()[j];
      fx(2 * n + j, n + j) = -motor.joint_back_emf() / motor.inductance;
      fx(2 * n + j, 2 * n + j) = -motor.resistance / motor.inductance;
      fu(2 * n + j, j) = 1.0 / motor.inductance;
    }
  }
}

void ArmDerivatives::lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                        const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                                        Eigen::MatrixXd& hessian) {
  Impl& m = *impl_;
  check::size("ArmDerivatives lam", m.nx(), lam.size());
  Eigen::VectorXd f;
  Eigen::MatrixXd fx, fu;
  jacobians(x, u, f, fx, fu);
  const int n = m.n(), nx = m.nx(), nu = m.nu(), nm = m.nm(), nz = nx + nu, d = nm + n;
  gradient.resize(nz);
  gradient << fx.transpose() * lam, fu.transpose() * lam;

  // mu = M_eff^-1 lam_a, then the Hessian of phi(w) = mu' R_nl(w) over w = (m, a).
  const int a_row = m.a_row();
  Eigen::VectorXd mu = lam.segment(a_row, n);
  m.model.effective_mass_factor(m.data).solve_in_place(mu);
  const Eigen::VectorXd a = f.segment(a_row, n);
  const SecondInner zero = constant<SecondInner>(0.0, d);
  Eigen::Matrix<Second, Eigen::Dynamic, 1> ms(nm), as(n), R;
  const auto seed = [&](double value, int index) {
    Second s;
    s.value() = variable<SecondInner>(value, d, index);
    s.derivatives() =
        Eigen::Matrix<SecondInner, Eigen::Dynamic, 1, 0, kMaxSecond, 1>::Constant(d, zero);
    s.derivatives()[index] = constant<SecondInner>(1.0, d);
    return s;
  };
  for (int i = 0; i < nm; ++i) ms[i] = seed(x[i], i);
  for (int j = 0; j < n; ++j) as[j] = seed(a[j], nm + j);
  m.second.implicit_residual(m.second_data, ms, as, R);
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(d, d);
  for (int j = 0; j < n; ++j) {
    const auto& outer = R[j].derivatives();
    for (int r = 0; r < d && r < outer.size(); ++r) {
      const auto& inner = outer[r].derivatives();
      for (int c = 0; c < d && c < inner.size(); ++c) W(r, c) += mu[j] * inner[c];
    }
  }
  // P = dw/dz: m is the first nm components of z, a has Jacobian A.
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(d, nz);
  P.topLeftCorner(nm, nm).setIdentity();
  P.bottomRows(n) = m.A;
  hessian = -P.transpose() * (0.5 * (W + W.transpose())) * P;
}

}  // namespace mintime::models
