#pragma once

#include <string>

namespace mintime::models {

/// Armature-controlled DC motor driving a joint through a gear (paper 001, eqs 3-4):
///   R i + L di/dt + Ke dtheta_m/dt = u,   tau_m = Kt i,   theta_m = N q,   tau_joint = N tau_m.
struct DcMotor {
  double resistance = 1.0;         ///< R: armature resistance [Ohm]
  double inductance = 0.0;         ///< L: armature inductance [H]; 0 gives a second-order model
  double back_emf_constant = 1.0;  ///< Ke [V s/rad] at the motor shaft
  double torque_constant = 1.0;    ///< Kt [N m/A]
  double gear_ratio = 1.0;         ///< N: motor angle per joint angle [-]
  double rotor_inertia = 0.0;      ///< I_m: rotor inertia at the motor shaft [kg m^2]
  double voltage_min = -1.0;       ///< lower input bound [V]
  double voltage_max = 1.0;        ///< upper input bound [V]

  /// Torque at the joint per ampere, N Kt [N m/A].
  double joint_torque_per_amp() const { return gear_ratio * torque_constant; }
  /// Back-emf at the motor per joint rate, N Ke [V s/rad].
  double joint_back_emf() const { return gear_ratio * back_emf_constant; }
  /// The static model's (L = 0) back-emf damping at the joint, N Kt N Ke / R [N m s].
  double static_damping() const { return joint_torque_per_amp() * joint_back_emf() / resistance; }
  /// Reflected rotor inertia at the joint, N^2 I_m [kg m^2].
  double reflected_inertia() const { return gear_ratio * gear_ratio * rotor_inertia; }

  /// Throws InvalidArgument naming `name` unless R, Ke, Kt, N > 0, L, I_m >= 0 (all finite) and
  /// voltage_min < voltage_max.
  void validate(const std::string& name) const;
};

}  // namespace mintime::models
