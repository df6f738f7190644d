// The arm models' AD instantiations live here so that users compile them only once.
#include "mintime/models/arm_derivatives.hpp"

namespace mintime::models {

template class DynamicsDerivatives<ArmDynamicsTpl>;

}  // namespace mintime::models
