#include "mintime/control/time_optimal_pd.hpp"

#include <cmath>
#include <sstream>

#include "mintime/core/error.hpp"

namespace mintime::control {

double rigid_time_optimal_rho(double gain, double input_bound, double x1_0) {
  check::positive("rigid_time_optimal_rho gain (b)", gain);
  check::positive("rigid_time_optimal_rho input_bound (M)", input_bound);
  check::non_zero("rigid_time_optimal_rho x1_0 (initial displacement)", x1_0);
  return 2.0 * std::sqrt(gain * input_bound / std::abs(x1_0));
}

SaturatedPd rigid_time_optimal_pd(const models::DoubleIntegrator& plant, double x1_0, double k) {
  plant.validate();
  return SaturatedPd({k, rigid_time_optimal_rho(plant.gain, plant.input_bound, x1_0)},
                     plant.input_bound);
}

SaturatedPd rigid_time_optimal_pd(const models::DoubleIntegrator& plant, double x1_0, double k,
                                  double sampling_period) {
  SaturatedPd law = rigid_time_optimal_pd(plant, x1_0, k);
  check_sampling_limits(law.gains(), plant.gain, sampling_period);
  return law;
}

void check_sampling_limits(const PdGains& gains, double gain, double sampling_period) {
  gains.validate();
  check::positive("check_sampling_limits gain (b)", gain);
  check::positive("check_sampling_limits sampling_period (T) [s]", sampling_period);
  const double k_limit = 2.0 / (gain * sampling_period);
  const double rho_limit = 2.0 / sampling_period;
  std::ostringstream message;
  message.precision(6);
  if (!(gains.k < k_limit)) {
    message << "PD gain k: expected k < 2/(b T) = " << k_limit << " for T = " << sampling_period
            << " s (eq 4), got " << gains.k << "; shorten the sampling period or lower k";
    throw InvalidArgument(message.str());
  }
  if (!(gains.rho < rho_limit)) {
    message << "PD ratio rho: expected rho < 2/T = " << rho_limit
            << " 1/s for T = " << sampling_period << " s (eq 5), got " << gains.rho
            << "; shorten the sampling period";
    throw InvalidArgument(message.str());
  }
}

FlexiblePdDesign design_flexible_pd(const models::FlexibleArm& arm, double y1_0) {
  FlexiblePdDesign d{ocp::flexible_rest_to_rest(arm, y1_0), 0, 0, {0, 0}, 0, 0};
  const auto& s = d.bang_bang.switching_points;
  d.rho2 = std::abs(s[2].y2 / s[2].y1);
  // t_a = 0 (the move does not excite the mode) merges s1, s2, s3: line A is then line B.
  d.rho1 = s[1].y1 == s[0].y1 ? d.rho2 : std::abs((s[1].y2 - s[0].y2) / (s[1].y1 - s[0].y1));
  d.average_point = {(s[0].y1 + s[1].y1 + s[2].y1) / 3.0, (s[0].y2 + s[1].y2 + s[2].y2) / 3.0};
  d.rho_single = std::abs(d.average_point.y2 / d.average_point.y1);
  d.rho_rigid = rigid_time_optimal_rho(arm.rigid_gain(), arm.torque_bound, y1_0);
  return d;
}

}  // namespace mintime::control
