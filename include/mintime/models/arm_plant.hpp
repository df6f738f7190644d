#pragma once

#include "mintime/models/arm_dynamics.hpp"
#include "mintime/models/controlled_system.hpp"

namespace mintime::models {

/// An ArmDynamics as a plant for closed-loop simulation; the output is the whole state. Holds a
/// workspace, so one instance must not be used from two threads at once.
class ArmPlant final : public ControlledSystem {
 public:
  explicit ArmPlant(ArmDynamics model);

  const ArmDynamics& model() const { return model_; }
  int state_dim() const override { return model_.state_dim(); }
  int input_dim() const override { return model_.control_dim(); }
  int output_dim() const override { return model_.state_dim(); }
  void dynamics(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& u,
                Eigen::Ref<Eigen::VectorXd> dxdt) const override;
  void output(const Eigen::Ref<const Eigen::VectorXd>& x,
              Eigen::Ref<Eigen::VectorXd> y) const override;
  void output_rate(const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& dxdt,
                   Eigen::Ref<Eigen::VectorXd> dydt) const override;

 private:
  ArmDynamics model_;
  mutable ArmDynamics::Data data_;
  mutable Eigen::VectorXd x_, u_, dx_;
};

}  // namespace mintime::models
