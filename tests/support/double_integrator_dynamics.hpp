#pragma once

// x1' = x2, x2' = u - g - k x1 as DifferentiableDynamics for the indirect solver's tests: linear,
// so the Hessian of lam' f is zero. With g > 0 holding still costs u = g, as holding an arm
// against gravity does; with k > 0 it is a harmonic oscillator of frequency sqrt(k).

#include "mintime/ocp/dynamics_interface.hpp"

namespace mintime::testing {

class DoubleIntegratorDynamics final : public ocp::DifferentiableDynamics {
 public:
  explicit DoubleIntegratorDynamics(double gravity = 0.0, double stiffness = 0.0)
      : gravity_(gravity), stiffness_(stiffness) {}
  double gravity() const { return gravity_; }
  int state_dim() const override { return 2; }
  int control_dim() const override { return 1; }
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) override {
    f = Eigen::Vector2d(x[1], u[0] - gravity_ - stiffness_ * x[0]);
    fx = Eigen::Matrix2d{{0, 1}, {-stiffness_, 0}};
    fu = Eigen::Vector2d(0, 1);
  }
  void lagrangian_hessian(const Eigen::VectorXd&, const Eigen::VectorXd&,
                          const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                          Eigen::MatrixXd& H) override {
    gradient = Eigen::Vector3d(-stiffness_ * lam[1], lam[0], lam[1]);
    H = Eigen::Matrix3d::Zero();
  }

 private:
  double gravity_, stiffness_;
};

}  // namespace mintime::testing
