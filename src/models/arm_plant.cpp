#include "mintime/models/arm_plant.hpp"

namespace mintime::models {

ArmPlant::ArmPlant(ArmDynamics model)
    : model_(std::move(model)),
      data_(model_),
      x_(model_.state_dim()),
      u_(model_.control_dim()),
      dx_(model_.state_dim()) {}

void ArmPlant::dynamics(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                        const Eigen::Ref<const Eigen::VectorXd>& u,
                        Eigen::Ref<Eigen::VectorXd> dxdt) const {
  x_ = x;
  u_ = u;
  model_.dynamics(data_, x_, u_, dx_);
  dxdt = dx_;
}

void ArmPlant::output(const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> y) const {
  y = x;
}

void ArmPlant::output_rate(const Eigen::Ref<const Eigen::VectorXd>&,
                           const Eigen::Ref<const Eigen::VectorXd>& dxdt,
                           Eigen::Ref<Eigen::VectorXd> dydt) const {
  dydt = dxdt;
}

}  // namespace mintime::models
