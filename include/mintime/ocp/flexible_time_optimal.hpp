#pragma once

#include <array>

#include "mintime/models/flexible_arm.hpp"
#include "mintime/ocp/bang_bang_schedule.hpp"

namespace mintime::ocp {

/// A point of the output phase plane (angle y1 [rad], rate y2 [rad/s]).
struct PhasePoint {
  double y1;
  double y2;
};

/// Time-optimal rest-to-rest move of the one-mode flexible arm (paper 003, eqs 9, 10, 13, 14):
/// four bang-bang intervals t_f/2 - t_a, t_a, t_a, t_f/2 - t_a with alternating sign.
struct FlexibleRestToRest {
  double travel_time;    ///< t_f [s]
  double t_a;            ///< length of the two inner intervals [s]
  double residual_eq9;   ///< (t_f/2)^2 - 2 t_a^2 - |y1_0| / (b0^2 M) [s^2], ~0 at the solution
  double residual_eq10;  ///< cos(omega t_f / 2) - 2 cos(omega t_a) + 1 [-], ~0 at the solution
  BangBangSchedule schedule;
  std::array<PhasePoint, 3> switching_points;   ///< s1, s2, s3 by eq 14
  std::array<Eigen::Vector4d, 4> modal_states;  ///< modal state at s1, s2, s3 and at t_f
};

/// Solves eqs 9-10 for the meant root and propagates eq 14.
///
/// Eq 9 gives t_f as a function of t_a; eq 10 then has infinitely many roots. The meant one is the
/// shortest move: the smallest t_a >= 0 at which eq 10 holds. It lies in [0, pi/omega] (eq 10 is
/// <= 0 at t_a = 0 and >= 2 at t_a = pi/omega); it is bracketed by a scan finer than the fastest
/// oscillation of eq 10 and polished with TOMS 748 (docs/derivations/flexible_bang_bang.md).
/// Throws InvalidArgument for an invalid arm or y1_0 = 0.
FlexibleRestToRest flexible_rest_to_rest(const models::FlexibleArm& arm, double y1_0);

/// Eq 14: closed-form propagation of the modal state over one constant-control interval.
Eigen::Vector4d propagate_modal(const models::FlexibleArm& arm, const Eigen::Vector4d& x, double u,
                                double duration);

}  // namespace mintime::ocp
