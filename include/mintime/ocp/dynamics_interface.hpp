#pragma once

#include <Eigen/Core>
#include <memory>

namespace mintime::ocp {

/// What the optimal-control solvers need from a control-affine x' = f(x, u) = a(x) + B(x) u:
/// values, first derivatives and the Hessian of lam' f (the costate equations' derivative).
/// Implementations hold workspaces, so an instance is not shared between threads.
class DifferentiableDynamics {
 public:
  virtual ~DifferentiableDynamics() = default;
  virtual int state_dim() const = 0;
  virtual int control_dim() const = 0;
  virtual void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                         Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) = 0;
  /// f alone; the default evaluates every Jacobian, models override it when f is cheaper.
  virtual void value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) {
    Eigen::MatrixXd fx, fu;
    jacobians(x, u, f, fx, fu);
  }
  /// f and fx' lam (the PMP right-hand side's costate part); the default goes through
  /// jacobians(), models override it when a reverse sweep is cheaper than fx.
  virtual void value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                 const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                                 Eigen::VectorXd& adjoint) {
    Eigen::MatrixXd fx, fu;
    jacobians(x, u, f, fx, fu);
    adjoint.noalias() = fx.transpose() * lam;
  }
  /// Gradient and Hessian of lam' f over z = (x, u).
  virtual void lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                  const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                                  Eigen::MatrixXd& hessian) = 0;
  /// B(x) = df/du, which does not depend on u. The default evaluates every Jacobian at u = 0;
  /// models override it when B is cheaper on its own (the minimiser of H needs it first).
  virtual void input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu) {
    Eigen::VectorXd f;
    Eigen::MatrixXd fx;
    jacobians(x, Eigen::VectorXd::Zero(control_dim()), f, fx, fu);
  }
  /// jacobians() and lagrangian_hessian() at one point; models override it to share one pass.
  virtual void second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& lam, Eigen::VectorXd& f, Eigen::MatrixXd& fx,
                            Eigen::MatrixXd& fu, Eigen::VectorXd& gradient,
                            Eigen::MatrixXd& hessian) {
    jacobians(x, u, f, fx, fu);
    lagrangian_hessian(x, u, lam, gradient, hessian);
  }
};

/// Adapts any derivative engine with jacobians() and lagrangian_hessian() (ArmDerivatives,
/// DynamicsDerivatives<ModelTpl>), and its value(), value_and_adjoint(), input_matrix() and
/// second_order() where it has them.
template <class Engine>
class DynamicsAdapter final : public DifferentiableDynamics {
 public:
  explicit DynamicsAdapter(Engine engine) : engine_(std::move(engine)) {}
  int state_dim() const override { return engine_.state_dim(); }
  int control_dim() const override { return engine_.control_dim(); }
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) override {
    engine_.jacobians(x, u, f, fx, fu);
  }
  void lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                          Eigen::MatrixXd& hessian) override {
    engine_.lagrangian_hessian(x, u, lam, gradient, hessian);
  }
  void value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) override {
    if constexpr (requires { engine_.value(x, u, f); })
      engine_.value(x, u, f);
    else
      DifferentiableDynamics::value(x, u, f);
  }
  void value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                         Eigen::VectorXd& adjoint) override {
    if constexpr (requires { engine_.value_and_adjoint(x, u, lam, f, adjoint); })
      engine_.value_and_adjoint(x, u, lam, f, adjoint);
    else
      DifferentiableDynamics::value_and_adjoint(x, u, lam, f, adjoint);
  }
  void input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu) override {
    if constexpr (requires { engine_.input_matrix(x, fu); })
      engine_.input_matrix(x, fu);
    else
      DifferentiableDynamics::input_matrix(x, fu);
  }
  void second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& lam,
                    Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu,
                    Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) override {
    if constexpr (requires { engine_.second_order(x, u, lam, f, fx, fu, gradient, hessian); })
      engine_.second_order(x, u, lam, f, fx, fu, gradient, hessian);
    else
      DifferentiableDynamics::second_order(x, u, lam, f, fx, fu, gradient, hessian);
  }

 private:
  Engine engine_;
};

}  // namespace mintime::ocp
