// Fixed-size AD engine for nm = 12 mechanical states and 18 Hessian directions.
#include "arm_derivative_engine.hpp"

namespace mintime::models::detail {

std::unique_ptr<ArmDerivativeEngine> make_engine_12_18(const ArmDynamics& model) {
  return std::make_unique<FixedEngine<12, 18>>(model);
}

}  // namespace mintime::models::detail
