#include "mintime/ocp/flexible_time_optimal.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <numbers>

#include "mintime/core/error.hpp"

namespace mintime::ocp {

Eigen::Vector4d propagate_modal(const models::FlexibleArm& arm, const Eigen::Vector4d& x, double u,
                                double t) {
  const double w = arm.omega, c = std::cos(w * t), s = std::sin(w * t);
  Eigen::Vector4d next;
  next[0] = 0.5 * u * arm.b0 * t * t + x[1] * t + x[0];
  next[1] = u * arm.b0 * t + x[1];
  next[2] = arm.b1 * u / (w * w) * (1.0 - c) + x[3] / w * s + x[2] * c;
  next[3] = arm.b1 * u / w * s + x[3] * c - x[2] * w * s;
  return next;
}

FlexibleRestToRest flexible_rest_to_rest(const models::FlexibleArm& arm, double y1_0) {
  arm.validate();
  check::non_zero("flexible_rest_to_rest y1_0 (initial angle) [rad]", y1_0);
  const double w = arm.omega, M = arm.torque_bound;
  const double rigid = std::abs(y1_0) / (arm.b0 * arm.b0 * M);  // (t_f/2)^2 - 2 t_a^2, eq 9
  const auto half_travel = [rigid](double ta) { return std::sqrt(rigid + 2.0 * ta * ta); };
  const auto eq10 = [&](double ta) {
    return std::cos(w * half_travel(ta)) - 2.0 * std::cos(w * ta) + 1.0;
  };

  // d/dt_a of the phase w*half_travel is at most sqrt(2) w, so 512 cells over [0, pi/w] sample
  // each oscillation of eq 10 many times; the first sign change is the shortest move.
  const double upper = std::numbers::pi / w;
  constexpr int cells = 512;
  double ta = 0.0;
  double lo = 0.0, f_lo = eq10(0.0);
  if (f_lo != 0.0) {
    bool bracketed = false;
    for (int i = 1; i <= cells && !bracketed; ++i) {
      const double hi = upper * i / cells, f_hi = eq10(hi);
      if ((f_lo < 0.0) != (f_hi < 0.0) || f_hi == 0.0) {
        std::uintmax_t iterations = 200;
        auto tol = boost::math::tools::eps_tolerance<double>(52);
        auto root = boost::math::tools::toms748_solve(eq10, lo, hi, f_lo, f_hi, tol, iterations);
        ta = 0.5 * (root.first + root.second);
        bracketed = true;
      }
      lo = hi;
      f_lo = f_hi;
    }
    if (!bracketed) throw std::logic_error("flexible_rest_to_rest: eq 10 not bracketed");
  }

  FlexibleRestToRest r;
  r.t_a = ta;
  r.travel_time = 2.0 * half_travel(ta);
  r.residual_eq9 = std::pow(r.travel_time / 2.0, 2) - 2.0 * ta * ta - rigid;
  r.residual_eq10 = eq10(ta);

  const double sign = y1_0 > 0 ? 1.0 : -1.0;
  const double outer = r.travel_time / 2.0 - ta;
  const std::array<double, 4> durations{outer, ta, ta, outer};
  r.schedule.times = {0.0};
  Eigen::Vector4d x = arm.rest_state(y1_0);
  for (int i = 1; i <= 4; ++i) {
    const double level = (i % 2 == 1 ? -1.0 : 1.0) * sign * M;  // eq 14: (-1)^i sign(y1_0) M
    r.schedule.times.push_back(r.schedule.times.back() + durations[i - 1]);
    r.schedule.levels.push_back(level);
    x = propagate_modal(arm, x, level, durations[i - 1]);
    r.modal_states[i - 1] = x;
    if (i <= 3)
      r.switching_points[i - 1] = {arm.b0 * x[0] + arm.b1 * x[2], arm.b0 * x[1] + arm.b1 * x[3]};
  }
  return r;
}

}  // namespace mintime::ocp
