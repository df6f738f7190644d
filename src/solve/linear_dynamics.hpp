#pragma once

#include <Eigen/Core>

#include "mintime/ocp/dynamics_interface.hpp"

namespace mintime::solve {

/// x' = A x + B u for the solvers: constant Jacobians, and lam' f has no curvature, so its Hessian
/// is zero and its gradient is (A' lam, B' lam).
class LinearDynamics final : public ocp::DifferentiableDynamics {
 public:
  LinearDynamics(Eigen::MatrixXd A, Eigen::MatrixXd B) : A_(std::move(A)), B_(std::move(B)) {}
  int state_dim() const override { return static_cast<int>(A_.rows()); }
  int control_dim() const override { return static_cast<int>(B_.cols()); }
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) override {
    f.noalias() = A_ * x;
    f.noalias() += B_ * u;
    fx = A_;
    fu = B_;
  }
  void lagrangian_hessian(const Eigen::VectorXd&, const Eigen::VectorXd&,
                          const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                          Eigen::MatrixXd& hessian) override {
    const int nx = state_dim(), nu = control_dim();
    gradient.resize(nx + nu);
    gradient.head(nx).noalias() = A_.transpose() * lam;
    gradient.tail(nu).noalias() = B_.transpose() * lam;
    hessian.setZero(nx + nu, nx + nu);
  }

 private:
  Eigen::MatrixXd A_, B_;
};

}  // namespace mintime::solve
