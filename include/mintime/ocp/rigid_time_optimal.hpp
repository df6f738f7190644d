#pragma once

#include "mintime/models/double_integrator.hpp"
#include "mintime/ocp/bang_bang_schedule.hpp"

namespace mintime::ocp {

/// Time-optimal rest-to-rest move of dx1/dt = x2, dx2/dt = b u, |u| <= M from x1 = x1_0 to the
/// origin: one switch at half time, travel time t_f = 2 sqrt(|x1_0| / (b M)) (paper 003's missing
/// eq 6).
struct RigidRestToRest {
  double travel_time;         ///< t_f [s]
  double switch_time;         ///< t_f / 2 [s]
  double switching_position;  ///< x1 at the switch = x1_0 / 2
  double switching_velocity;  ///< x2 at the switch = -sign(x1_0) sqrt(b M |x1_0|)
  BangBangSchedule schedule;  ///< u = -sign(x1_0) M, then +sign(x1_0) M
};

/// Throws InvalidArgument for an invalid plant or x1_0 = 0 (nothing to move).
RigidRestToRest rigid_rest_to_rest(const models::DoubleIntegrator& plant, double x1_0);

}  // namespace mintime::ocp
