#pragma once

#include "mintime/models/arm_dynamics.hpp"
#include "mintime/models/dynamics_derivatives.hpp"

namespace mintime::models {

/// Exact Jacobians and Lagrangian Hessians of an ArmDynamics (compiled once in the library).
using ArmDerivatives = DynamicsDerivatives<ArmDynamicsTpl>;
extern template class DynamicsDerivatives<ArmDynamicsTpl>;

}  // namespace mintime::models
