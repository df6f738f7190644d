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
  /// Hessian of mu' R_nl(w) over w = (m, a), (nm + n) square, by nested forward-mode AD. Valid in
  /// every form; ArmDerivatives needs it for the jerk form only, the others having
  /// inverse_dynamics_hessian.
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

/// First: scalar with nm derivative directions; Inner/Second: nested scalars with nm + n.
template <class First, class Inner, class Second>
class ArmDerivativeEngineImpl final : public ArmDerivativeEngine {
 public:
  explicit ArmDerivativeEngineImpl(const ArmDynamics& model)
      : first_(model.cast<First>()),
        first_data_(first_),
        second_(model.cast<Second>()),
        second_data_(second_),
        n_(model.dof()),
        nm_(model.mechanical_dim()) {}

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

 private:
  ArmDynamicsTpl<First> first_;
  typename ArmDynamicsTpl<First>::Data first_data_;
  ArmDynamicsTpl<Second> second_;
  typename ArmDynamicsTpl<Second>::Data second_data_;
  int n_, nm_;
};

template <int NM, int D>
using FixedEngine = ArmDerivativeEngineImpl<
    Eigen::AutoDiffScalar<Eigen::Matrix<double, NM, 1>>,
    Eigen::AutoDiffScalar<Eigen::Matrix<double, D, 1>>,
    Eigen::AutoDiffScalar<Eigen::Matrix<Eigen::AutoDiffScalar<Eigen::Matrix<double, D, 1>>, D, 1>>>;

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
