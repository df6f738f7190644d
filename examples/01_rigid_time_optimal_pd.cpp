// Example 1: a rigid servo (double integrator) moved to the origin in minimum time, open loop
// (bang-bang) and in feedback with the time-optimal PD law of paper 003, eqs 2-3.
#include <cstdio>

#include "mintime/control/bang_bang_then_pd.hpp"
#include "mintime/control/response_summary.hpp"
#include "mintime/control/time_optimal_pd.hpp"
#include "mintime/ocp/rigid_time_optimal.hpp"

int main() {
  using namespace mintime;
  const models::DoubleIntegrator servo{2.0, 3.0};  // b = 2 rad/s^2 per N m, |u| <= 3 N m
  const double x0 = 1.2;                           // start 1.2 rad from the target
  const auto plant = servo.state_space();
  const auto optimal = ocp::rigid_rest_to_rest(servo, x0);
  std::printf("minimum time %.6f s, switch at %.6f s\n", optimal.travel_time, optimal.switch_time);

  control::SimulationOptions options;
  options.duration = 3.0 * optimal.travel_time;
  control::BangBangThenPd bang_bang(optimal.schedule);
  control::SaturatedPd pd = control::rigid_time_optimal_pd(servo, x0, 300.0);
  std::printf("%-22s %12s %12s %12s\n", "law", "2% t_s [s]", "overshoot %", "int|u| [N m s]");
  for (auto [name, law] : {std::pair<const char*, control::FeedbackLaw*>{"bang-bang", &bang_bang},
                           {"time-optimal PD k=300", &pd}}) {
    const auto result = control::simulate(plant, *law, Eigen::Vector2d(x0, 0.0), options);
    const auto summary = control::summarize_response(result, plant, 0.0, 0.02);
    std::printf("%-22s %12.6f %12.4f %12.6f\n", name, summary.settling_time,
                summary.overshoot_percent, summary.effort.integral);
    if (summary.status != Status::success) return 1;
  }
  return 0;
}
