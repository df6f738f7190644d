#pragma once

#include <Eigen/Core>
#include <memory>

namespace mintime::ocp {

/// What the optimal-control solvers need from x' = f(x, u): values, first derivatives and the
/// Hessian of lam' f (the costate equations' derivative). Implementations hold workspaces, so an
/// instance is not shared between threads.
class DifferentiableDynamics {
 public:
  virtual ~DifferentiableDynamics() = default;
  virtual int state_dim() const = 0;
  virtual int control_dim() const = 0;
  virtual void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                         Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) = 0;
  /// Gradient and Hessian of lam' f over z = (x, u).
  virtual void lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                  const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                                  Eigen::MatrixXd& hessian) = 0;
};

/// Adapts any derivative engine with the same three member functions (ArmDerivatives,
/// DynamicsDerivatives<ModelTpl>).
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

 private:
  Engine engine_;
};

}  // namespace mintime::ocp
