#pragma once

#include <Eigen/Core>

namespace mintime::models {

/// A plant as the closed-loop simulator sees it: dx/dt = f(t, x, u), measured output y = h(x).
/// Implementations must not allocate in dynamics() or output(): they run inside integrator steps.
class ControlledSystem {
 public:
  virtual ~ControlledSystem() = default;
  virtual int state_dim() const = 0;
  virtual int input_dim() const = 0;
  virtual int output_dim() const = 0;
  virtual void dynamics(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                        const Eigen::Ref<const Eigen::VectorXd>& u,
                        Eigen::Ref<Eigen::VectorXd> dxdt) const = 0;
  virtual void output(const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> y) const = 0;
  /// dy/dt given x and dx/dt (the chain rule through h).
  virtual void output_rate(const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& dxdt,
                           Eigen::Ref<Eigen::VectorXd> dydt) const = 0;
};

}  // namespace mintime::models
