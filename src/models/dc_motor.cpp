#include "mintime/models/dc_motor.hpp"

#include "mintime/core/error.hpp"

namespace mintime::models {

void DcMotor::validate(const std::string& name) const {
  check::positive(name + ".resistance (R) [Ohm]", resistance);
  check::non_negative(name + ".inductance (L) [H]", inductance);
  check::positive(name + ".back_emf_constant (Ke) [V s/rad]", back_emf_constant);
  check::positive(name + ".torque_constant (Kt) [N m/A]", torque_constant);
  check::positive(name + ".gear_ratio (N)", gear_ratio);
  check::non_negative(name + ".rotor_inertia (I_m) [kg m^2]", rotor_inertia);
  check::ordered(name + " voltage bounds [V]", voltage_min, voltage_max);
}

}  // namespace mintime::models
