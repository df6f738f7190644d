// Example 3: the double-line PD law run by a digital controller (zero-order hold, period T) on a
// plant whose rigid-mode gain b0 is 10 % off the controller's model; the sampling-period limits of
// eqs 4-5 are checked first.
#include <cstdio>

#include "mintime/control/double_line_pd.hpp"
#include "mintime/control/response_summary.hpp"
#include "mintime/control/time_optimal_pd.hpp"
#include "mintime/core/error.hpp"

int main() {
  using namespace mintime;
  const auto model = models::FlexibleArm::from_data({0.151, 211.5, 92.9, 15.0});
  const double y0 = 0.3, k = 125.0, T = 1e-4;
  const auto design = control::design_flexible_pd(model, y0);
  const double high_frequency_gain = model.b0 * model.b0 + model.b1 * model.b1;
  for (double rho : {design.rho1, design.rho2})
    control::check_sampling_limits({k, rho}, high_frequency_gain, T);
  try {
    control::check_sampling_limits({k, design.rho1}, high_frequency_gain, 1e-3);
  } catch (const InvalidArgument& e) {
    std::printf("T = 1 ms is refused: %s\n", e.what());
  }

  auto plant_arm = model;
  plant_arm.b0 *= 1.10;
  const auto plant = plant_arm.state_space();
  control::DoubleLinePd law(k, design.rho1, design.rho2, design.bang_bang.switching_points[1], y0,
                            model.torque_bound);
  control::SimulationOptions options;
  options.duration = 0.5;
  for (double period : {0.0, T}) {
    options.sampling_period = period;
    const auto result = control::simulate(plant, law, plant_arm.rest_state(y0), options);
    const auto summary = control::summarize_response(result, plant, 0.0, 0.02);
    std::printf("%-24s 2%% t_s = %.6f s, overshoot %.3f %%, int|u| = %.4f N m s\n",
                period > 0 ? "sampled, T = 0.1 ms:" : "continuous:", summary.settling_time,
                summary.overshoot_percent, summary.effort.integral);
    if (summary.status != Status::success) return 1;
  }
  return 0;
}
