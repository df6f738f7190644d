#pragma once

// Exact derivatives of x' = f(x, u) by forward-mode automatic differentiation of the same
// templated code that computes f: Jacobians (one pass with nx + nu directions) and the Hessian of
// lam' f needed by the costate equations (forward over forward).

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "mintime/core/error.hpp"

namespace mintime::models {

/// Most derivative directions the Jacobian scalar holds without heap allocation.
inline constexpr int kMaxJacobianDirections = 40;

/// Scalar for Jacobians: derivatives stored inline (no allocation per operation).
using JacobianScalar =
    Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJacobianDirections, 1>>;
/// Scalars for Hessians: second-order forward mode (heap-allocated derivative vectors).
using HessianInnerScalar = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using HessianScalar = Eigen::AutoDiffScalar<Eigen::Matrix<HessianInnerScalar, Eigen::Dynamic, 1>>;

/// For a model family ModelTpl<S> with Data, dynamics(Data&, x, u, dx), state_dim(), control_dim()
/// and cast<T>(): the model cast once to the AD scalars, with workspaces.
template <template <class> class ModelTpl>
class DynamicsDerivatives {
 public:
  explicit DynamicsDerivatives(const ModelTpl<double>& model);

  int state_dim() const { return model_.state_dim(); }
  int control_dim() const { return model_.control_dim(); }
  const ModelTpl<double>& model() const { return model_; }

  /// f(x, u).
  void value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f);

  /// f, df/dx (nx x nx) and df/du (nx x nu).
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu);

  /// For a multiplier lam (size nx): the gradient of lam' f with respect to z = (x, u) and its
  /// Hessian (symmetric, (nx + nu) square).
  void lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                          Eigen::MatrixXd& hessian);

 private:
  template <class AD>
  static AD seeded(double value, int directions, int index) {
    AD a;
    a.value() = value;
    a.derivatives() = AD::DerType::Unit(directions, index);
    return a;
  }

  ModelTpl<double> model_;
  typename ModelTpl<double>::Data data_;
  ModelTpl<JacobianScalar> jacobian_model_;
  typename ModelTpl<JacobianScalar>::Data jacobian_data_;
  ModelTpl<HessianScalar> hessian_model_;
  typename ModelTpl<HessianScalar>::Data hessian_data_;
};

template <template <class> class ModelTpl>
DynamicsDerivatives<ModelTpl>::DynamicsDerivatives(const ModelTpl<double>& model)
    : model_(model),
      data_(model_),
      jacobian_model_(model.template cast<JacobianScalar>()),
      jacobian_data_(jacobian_model_),
      hessian_model_(model.template cast<HessianScalar>()),
      hessian_data_(hessian_model_) {
  const int n = model.state_dim() + model.control_dim();
  if (n > kMaxJacobianDirections)
    throw InvalidArgument("DynamicsDerivatives: state_dim + control_dim = " + std::to_string(n) +
                          " exceeds " + std::to_string(kMaxJacobianDirections));
}

template <template <class> class ModelTpl>
void DynamicsDerivatives<ModelTpl>::value(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                          Eigen::VectorXd& f) {
  model_.dynamics(data_, x, u, f);
}

template <template <class> class ModelTpl>
void DynamicsDerivatives<ModelTpl>::jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                              Eigen::VectorXd& f, Eigen::MatrixXd& fx,
                                              Eigen::MatrixXd& fu) {
  const int nx = state_dim(), nu = control_dim(), n = nx + nu;
  check::size("DynamicsDerivatives x", nx, x.size());
  check::size("DynamicsDerivatives u", nu, u.size());
  using V = Eigen::Matrix<JacobianScalar, Eigen::Dynamic, 1>;
  V xs(nx), us(nu), fs;
  for (int i = 0; i < nx; ++i) xs[i] = seeded<JacobianScalar>(x[i], n, i);
  for (int i = 0; i < nu; ++i) us[i] = seeded<JacobianScalar>(u[i], n, nx + i);
  jacobian_model_.dynamics(jacobian_data_, xs, us, fs);
  f.resize(nx);
  fx.resize(nx, nx);
  fu.resize(nx, nu);
  for (int r = 0; r < nx; ++r) {
    f[r] = fs[r].value();
    const auto& d = fs[r].derivatives();
    for (int c = 0; c < n; ++c) {
      const double v = d.size() ? d[c] : 0.0;  // a constant output has no derivative vector
      if (c < nx) {
        fx(r, c) = v;
      } else {
        fu(r, c - nx) = v;
      }
    }
  }
}

template <template <class> class ModelTpl>
void DynamicsDerivatives<ModelTpl>::lagrangian_hessian(const Eigen::VectorXd& x,
                                                       const Eigen::VectorXd& u,
                                                       const Eigen::VectorXd& lam,
                                                       Eigen::VectorXd& gradient,
                                                       Eigen::MatrixXd& hessian) {
  const int nx = state_dim(), nu = control_dim(), n = nx + nu;
  check::size("DynamicsDerivatives x", nx, x.size());
  check::size("DynamicsDerivatives u", nu, u.size());
  check::size("DynamicsDerivatives lam", nx, lam.size());
  using Inner = HessianInnerScalar;
  using V = Eigen::Matrix<HessianScalar, Eigen::Dynamic, 1>;
  const Inner zero(0.0, Eigen::VectorXd::Zero(n));
  V xs(nx), us(nu), fs;
  for (int i = 0; i < n; ++i) {
    HessianScalar z;
    z.value() = seeded<Inner>(i < nx ? x[i] : u[i - nx], n, i);
    z.derivatives() = Eigen::Matrix<Inner, Eigen::Dynamic, 1>::Constant(n, zero);
    z.derivatives()[i] = Inner(1.0, Eigen::VectorXd::Zero(n));
    (i < nx ? xs[i] : us[i - nx]) = z;
  }
  hessian_model_.dynamics(hessian_data_, xs, us, fs);
  HessianScalar s(zero, Eigen::Matrix<Inner, Eigen::Dynamic, 1>::Constant(n, zero));
  for (int r = 0; r < nx; ++r) s += lam[r] * fs[r];
  gradient.resize(n);
  hessian.resize(n, n);
  for (int i = 0; i < n; ++i) {
    gradient[i] = s.value().derivatives()[i];
    const auto& row = s.derivatives()[i].derivatives();
    for (int k = 0; k < n; ++k) hessian(i, k) = row.size() ? row[k] : 0.0;
  }
  hessian = (0.5 * (hessian + hessian.transpose())).eval();
}

}  // namespace mintime::models
