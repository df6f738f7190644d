#pragma once

// The AD part of ArmDerivatives, for one choice of derivative scalars. Fixed derivative sizes are
// several times faster than run-time sizes, so common sizes get their own engines, each compiled in
// its own file (arm_derivative_engine_*.cpp).

#include <Eigen/Core>
#include <memory>
#include <unsupported/Eigen/AutoDiff>

#include "mintime/models/arm_dynamics.hpp"
#include "mintime/models/inverse_dynamics_derivatives.hpp"

namespace mintime::models::detail {

class ArmDerivativeEngine {
 public:
  virtual ~ArmDerivativeEngine() = default;
  /// dR_nl/dm (n x nm) at the mechanical state m and highest derivative a.
  virtual void residual_jacobian(const Eigen::VectorXd& m, const Eigen::VectorXd& a,
                                 Eigen::MatrixXd& jacobian) = 0;
  /// Hessian of mu' R_nl(w) over w = (m, a), (nm + n) square.
  virtual void residual_hessian(const Eigen::VectorXd& m, const Eigen::VectorXd& a,
                                const Eigen::VectorXd& mu, Eigen::MatrixXd& hessian) = 0;
};

template <class AD>
AD ad_variable(double value, int directions, int index) {
  AD a;
  a.value() = value;
  a.derivatives() = AD::DerType::Unit(directions, index);
  return a;
}

template <class AD>
AD ad_constant(double value, int directions) {
  AD a;
  a.value() = value;
  a.derivatives() = AD::DerType::Zero(directions);
  return a;
}

/// First: scalar with nm derivative directions; Inner/Second: nested scalars with nm + n;
/// Tangent: scalar with n directions (the joint angles) for the second derivatives outside the
/// jerk form.
template <class First, class Inner, class Second, class Tangent>
class ArmDerivativeEngineImpl final : public ArmDerivativeEngine {
 public:
  explicit ArmDerivativeEngineImpl(const ArmDynamics& model)
      : first_(model.cast<First>()),
        first_data_(first_),
        second_(model.cast<Second>()),
        second_data_(second_),
        tangent_chain_(model.chain().template cast<Tangent>()),
        tangent_data_(tangent_chain_),
        chain_(model.chain()),
        chain_data_(chain_),
        n_(model.dof()),
        nm_(model.mechanical_dim()),
        jerk_form_(model.form() == ArmStateForm::voltage_jerk) {}

  void residual_jacobian(const Eigen::VectorXd& m, const Eigen::VectorXd& a,
                         Eigen::MatrixXd& jacobian) override {
    Eigen::Matrix<First, Eigen::Dynamic, 1> ms(nm_), as(n_), R;
    for (int i = 0; i < nm_; ++i) ms[i] = ad_variable<First>(m[i], nm_, i);
    for (int j = 0; j < n_; ++j) as[j] = ad_constant<First>(a[j], nm_);
    first_.implicit_residual(first_data_, ms, as, R);
    jacobian.setZero(n_, nm_);
    for (int r = 0; r < n_; ++r)
      for (int c = 0; c < nm_ && c < R[r].derivatives().size(); ++c)
        jacobian(r, c) = R[r].derivatives()[c];
  }

  void residual_hessian(const Eigen::VectorXd& m, const Eigen::VectorXd& a,
                        const Eigen::VectorXd& mu, Eigen::MatrixXd& hessian) override {
    if (jerk_form_)
      nested_residual_hessian(m, a, mu, hessian);
    else
      tangent_residual_hessian(m, a, mu, hessian);
  }

 private:
  /// Outside the jerk form R_nl = ID(q, dq, a) + terms linear in (dq, a), so the Hessian of
  /// phi = mu' R_nl over w = (q, dq, a) is that of mu' ID = mu' (M(q) a + c(q, dq) + g(q)), whose
  /// structure leaves only the q directions to automatic differentiation:
  ///   q-q, dq-q: one AD pass (n directions, on q) over the analytic tangent recursion;
  ///   dq-dq:     ID is quadratic in dq, so column k is d tau / d dq at dq = e_k, times mu;
  ///   a-q:       d (M(q) mu) / dq, the q tangent of ID(q, 0, mu) without gravity;
  ///   a-a, a-dq: zero (ID is linear in a, and M does not depend on dq).
  /// Each block is exact; n + 1 plain tangent passes cost far less than AD in 3n directions.
  void tangent_residual_hessian(const Eigen::VectorXd& m, const Eigen::VectorXd& a,
                                const Eigen::VectorXd& mu, Eigen::MatrixXd& hessian) {
    const int n = n_, d = 3 * n;
    Eigen::Matrix<Tangent, Eigen::Dynamic, 1> q(n), dq(n), as(n);
    for (int j = 0; j < n; ++j) {
      q[j] = ad_variable<Tangent>(m[j], n, j);
      dq[j] = ad_constant<Tangent>(m[n + j], n);
      as[j] = ad_constant<Tangent>(a[j], n);
    }
    inverse_dynamics_derivatives(tangent_chain_, tangent_data_, tangents_, q, dq, as, dtau_dq_,
                                 dtau_dv_);
    hessian.setZero(d, d);
    for (int r = 0; r < n; ++r) {
      Tangent gq = ad_constant<Tangent>(0.0, n), gv = ad_constant<Tangent>(0.0, n);
      for (int j = 0; j < n; ++j) {
        gq += mu[j] * dtau_dq_(j, r);
        gv += mu[j] * dtau_dv_(j, r);
      }
      hessian.block(r, 0, 1, n) = gq.derivatives().transpose();
      hessian.block(n + r, 0, 1, n) = gv.derivatives().transpose();
    }
    hessian.block(0, n, n, n) = hessian.block(n, 0, n, n).transpose();
    const Eigen::VectorXd qd = m.head(n), zero = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd unit(n);
    for (int k = 0; k < n; ++k) {
      unit = Eigen::VectorXd::Unit(n, k);
      inverse_dynamics_derivatives(chain_, chain_data_, plain_tangents_, qd, unit, zero, Dq_, Dv_,
                                   false);
      hessian.block(n, n + k, n, 1) = Dv_.transpose() * mu;
    }
    inverse_dynamics_derivatives(chain_, chain_data_, plain_tangents_, qd, zero, mu, Dq_, Dv_,
                                 false);
    hessian.block(2 * n, 0, n, n) = Dq_;
    hessian.block(0, 2 * n, n, n) = Dq_.transpose();
  }

  void nested_residual_hessian(const Eigen::VectorXd& m, const Eigen::VectorXd& a,
                               const Eigen::VectorXd& mu, Eigen::MatrixXd& hessian) {
    const int d = nm_ + n_;
    const Inner zero = ad_constant<Inner>(0.0, d);
    const auto seed = [&](double value, int index) {
      Second s;
      s.value() = ad_variable<Inner>(value, d, index);
      s.derivatives().resize(d);
      for (int k = 0; k < d; ++k) s.derivatives()[k] = zero;
      s.derivatives()[index] = ad_constant<Inner>(1.0, d);
      return s;
    };
    Eigen::Matrix<Second, Eigen::Dynamic, 1> ms(nm_), as(n_), R;
    for (int i = 0; i < nm_; ++i) ms[i] = seed(m[i], i);
    for (int j = 0; j < n_; ++j) as[j] = seed(a[j], nm_ + j);
    second_.implicit_residual(second_data_, ms, as, R);
    hessian.setZero(d, d);
    for (int j = 0; j < n_; ++j) {
      const auto& outer = R[j].derivatives();
      for (int r = 0; r < d && r < outer.size(); ++r) {
        const auto& inner = outer[r].derivatives();
        for (int c = 0; c < d && c < inner.size(); ++c) hessian(r, c) += mu[j] * inner[c];
      }
    }
  }

  ArmDynamicsTpl<First> first_;
  typename ArmDynamicsTpl<First>::Data first_data_;
  ArmDynamicsTpl<Second> second_;
  typename ArmDynamicsTpl<Second>::Data second_data_;
  SerialChainTpl<Tangent> tangent_chain_;
  SerialChainData<Tangent> tangent_data_;
  InverseDynamicsTangents<Tangent> tangents_;
  Eigen::Matrix<Tangent, Eigen::Dynamic, Eigen::Dynamic> dtau_dq_, dtau_dv_;
  SerialChain chain_;
  SerialChainData<double> chain_data_;
  InverseDynamicsTangents<double> plain_tangents_;
  Eigen::MatrixXd Dq_, Dv_;
  int n_, nm_;
  bool jerk_form_;
};

template <int NM, int D>
using FixedEngine = ArmDerivativeEngineImpl<
    Eigen::AutoDiffScalar<Eigen::Matrix<double, NM, 1>>,
    Eigen::AutoDiffScalar<Eigen::Matrix<double, D, 1>>,
    Eigen::AutoDiffScalar<Eigen::Matrix<Eigen::AutoDiffScalar<Eigen::Matrix<double, D, 1>>, D, 1>>,
    Eigen::AutoDiffScalar<Eigen::Matrix<double, D - NM, 1>>>;

/// An engine with fixed sizes (nm, nm + n) when one is compiled in, else with run-time sizes.
std::unique_ptr<ArmDerivativeEngine> make_arm_derivative_engine(const ArmDynamics& model);

// One factory per compiled size pair (defined in arm_derivative_engine_*.cpp).
std::unique_ptr<ArmDerivativeEngine> make_engine_4_6(const ArmDynamics& model);
std::unique_ptr<ArmDerivativeEngine> make_engine_6_8(const ArmDynamics& model);
std::unique_ptr<ArmDerivativeEngine> make_engine_6_9(const ArmDynamics& model);
std::unique_ptr<ArmDerivativeEngine> make_engine_9_12(const ArmDynamics& model);
std::unique_ptr<ArmDerivativeEngine> make_engine_12_18(const ArmDynamics& model);
std::unique_ptr<ArmDerivativeEngine> make_engine_14_21(const ArmDynamics& model);
std::unique_ptr<ArmDerivativeEngine> make_engine_dynamic(const ArmDynamics& model);

}  // namespace mintime::models::detail
