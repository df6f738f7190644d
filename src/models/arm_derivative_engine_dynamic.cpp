// Run-time-sized AD engine (derivatives stored inline up to a capacity) and the size dispatch.
#include "arm_derivative_engine.hpp"

namespace mintime::models::detail {
namespace {

constexpr int kCapacity = 28;
using First = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kCapacity, 1>>;
using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kCapacity, 1>>;
using Second = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, Eigen::Dynamic, 1, 0, kCapacity, 1>>;

}  // namespace

std::unique_ptr<ArmDerivativeEngine> make_engine_dynamic(const ArmDynamics& model) {
  if (model.mechanical_dim() + model.dof() > kCapacity)
    throw InvalidArgument("ArmDerivatives: " + std::to_string(model.dof()) +
                          " joints exceed the derivative capacity (" + std::to_string(kCapacity) +
                          " directions)");
  return std::make_unique<ArmDerivativeEngineImpl<First, Inner, Second>>(model);
}

std::unique_ptr<ArmDerivativeEngine> make_arm_derivative_engine(const ArmDynamics& model) {
  const int nm = model.mechanical_dim(), d = nm + model.dof();
  if (nm == 4 && d == 6) return make_engine_4_6(model);
  if (nm == 6 && d == 8) return make_engine_6_8(model);
  if (nm == 6 && d == 9) return make_engine_6_9(model);
  if (nm == 9 && d == 12) return make_engine_9_12(model);
  if (nm == 12 && d == 18) return make_engine_12_18(model);
  if (nm == 14 && d == 21) return make_engine_14_21(model);
  return make_engine_dynamic(model);
}

}  // namespace mintime::models::detail
