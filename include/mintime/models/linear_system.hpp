#pragma once

#include <Eigen/Core>

#include "mintime/models/controlled_system.hpp"

namespace mintime::models {

/// dx/dt = A x + B u, y = C x. Dimensions are checked on construction.
class LinearSystem final : public ControlledSystem {
 public:
  LinearSystem(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C);

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& B() const { return B_; }
  const Eigen::MatrixXd& C() const { return C_; }

  int state_dim() const override { return static_cast<int>(A_.rows()); }
  int input_dim() const override { return static_cast<int>(B_.cols()); }
  int output_dim() const override { return static_cast<int>(C_.rows()); }
  void dynamics(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& u,
                Eigen::Ref<Eigen::VectorXd> dxdt) const override;
  void output(const Eigen::Ref<const Eigen::VectorXd>& x,
              Eigen::Ref<Eigen::VectorXd> y) const override;
  void output_rate(const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& dxdt,
                   Eigen::Ref<Eigen::VectorXd> dydt) const override;

 private:
  Eigen::MatrixXd A_, B_, C_;
};

}  // namespace mintime::models
