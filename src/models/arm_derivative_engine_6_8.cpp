// Fixed-size AD engine for nm = 6 mechanical states and 8 Hessian directions.
#include "arm_derivative_engine.hpp"

namespace mintime::models::detail {

std::unique_ptr<ArmDerivativeEngine> make_engine_6_8(const ArmDynamics& model) {
  return std::make_unique<FixedEngine<6, 8>>(model);
}

}  // namespace mintime::models::detail
