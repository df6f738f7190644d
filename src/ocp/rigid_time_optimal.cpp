#include "mintime/ocp/rigid_time_optimal.hpp"

#include <cmath>

#include "mintime/core/error.hpp"

namespace mintime::ocp {

RigidRestToRest rigid_rest_to_rest(const models::DoubleIntegrator& plant, double x1_0) {
  plant.validate();
  check::non_zero("rigid_rest_to_rest x1_0 (initial displacement)", x1_0);
  const double b = plant.gain, M = plant.input_bound;
  const double sign = x1_0 > 0 ? 1.0 : -1.0;
  RigidRestToRest r;
  r.travel_time = 2.0 * std::sqrt(std::abs(x1_0) / (b * M));
  r.switch_time = r.travel_time / 2.0;
  r.switching_position = x1_0 / 2.0;
  r.switching_velocity = -sign * std::sqrt(b * M * std::abs(x1_0));
  r.schedule.times = {0.0, r.switch_time, r.travel_time};
  r.schedule.levels = {-sign * M, sign * M};
  return r;
}

}  // namespace mintime::ocp
