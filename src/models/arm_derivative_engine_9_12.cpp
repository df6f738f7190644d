// Fixed-size AD engine for nm = 9 mechanical states and 12 Hessian directions.
#include "arm_derivative_engine.hpp"

namespace mintime::models::detail {

std::unique_ptr<ArmDerivativeEngine> make_engine_9_12(const ArmDynamics& model) {
  return std::make_unique<FixedEngine<9, 12>>(model);
}

}  // namespace mintime::models::detail
