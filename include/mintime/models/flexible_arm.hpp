#pragma once

#include "mintime/models/linear_system.hpp"

namespace mintime::models {

/// Physical data of a single-link arm with one vibration mode (paper 003, section 3).
struct FlexibleArmData {
  double inertia;       ///< J: total inertia about the joint [kg m^2]
  double first_pole;    ///< P: first (clamped-free) natural frequency [Hz]
  double first_zero;    ///< Z: first zero of the joint-to-tip transfer function [Hz]
  double torque_bound;  ///< M: largest |u| [N m]
};

/// Modal model of paper 003, eqs 7-8: x = (x1, x2) rigid mode, (x3, x4) flexible mode,
///   dx/dt = A x + b u with A = [0 1 0 0; 0 0 0 0; 0 0 0 1; 0 0 -omega^2 0], b = (0, b0, 0, b1),
///   y = (b0 x1 + b1 x3, b0 x2 + b1 x4)  (angle [rad], angular rate [rad/s]).
struct FlexibleArm {
  double b0;            ///< rigid-mode input weight [kg^-1/2 m^-1]
  double b1;            ///< flexible-mode input weight [kg^-1/2 m^-1]
  double omega;         ///< natural frequency of the flexible mode [rad/s]
  double torque_bound;  ///< M [N m]

  /// Eq 16 with omega = 2 pi P: b0 = 1/sqrt(J), b1 = b0 sqrt(P^2/Z^2 - 1). The text writes
  /// omega = P; only omega in rad/s from P in Hz reproduces the published t_a and switching points
  /// (docs/derivations/flexible_arm_units.md). Throws unless J > 0, P > Z > 0, M > 0.
  static FlexibleArm from_data(const FlexibleArmData& data);

  /// Throws InvalidArgument unless b0 > 0, b1 > 0, omega > 0, M > 0 (all finite).
  void validate() const;
  LinearSystem state_space() const;
  /// Rigid-body gain of the output: d^2 y1/dt^2 = b0^2 u for the rigid mode alone.
  double rigid_gain() const { return b0 * b0; }
  /// Modal state at rest with output angle y1 (all of it in the rigid mode).
  Eigen::Vector4d rest_state(double y1) const;
};

}  // namespace mintime::models
