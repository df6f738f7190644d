// Fixed-size AD engine for nm = 14 mechanical states and 21 Hessian directions.
#include "arm_derivative_engine.hpp"

namespace mintime::models::detail {

std::unique_ptr<ArmDerivativeEngine> make_engine_14_21(const ArmDynamics& model) {
  return std::make_unique<FixedEngine<14, 21>>(model);
}

}  // namespace mintime::models::detail
