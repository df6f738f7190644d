// Fixed-size AD engine for nm = 4 mechanical states and 6 Hessian directions.
#include "arm_derivative_engine.hpp"

namespace mintime::models::detail {

std::unique_ptr<ArmDerivativeEngine> make_engine_4_6(const ArmDynamics& model) {
  return std::make_unique<FixedEngine<4, 6>>(model);
}

}  // namespace mintime::models::detail
