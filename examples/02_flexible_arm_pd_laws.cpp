// Example 2: a flexible single-link arm of your own (not the paper's), its time-optimal
// multi-switch bang-bang move and the PD laws of paper 003 compared on settling time.
#include <cstdio>

#include "mintime/control/bang_bang_then_pd.hpp"
#include "mintime/control/double_line_pd.hpp"
#include "mintime/control/optimal_pole_pd.hpp"
#include "mintime/control/response_summary.hpp"
#include "mintime/control/time_optimal_pd.hpp"

int main() {
  using namespace mintime;
  // J = 0.05 kg m^2, first pole 60 Hz, first zero 35 Hz, |u| <= 4 N m; move 0.7 rad.
  const auto arm = models::FlexibleArm::from_data({0.05, 60.0, 35.0, 4.0});
  const double y0 = 0.7;
  const auto plant = arm.state_space();
  const auto design = control::design_flexible_pd(arm, y0);
  std::printf("bang-bang: t_f = %.6f s, t_a = %.6f s, rho1 = %.3f, rho2 = %.3f 1/s\n",
              design.bang_bang.travel_time, design.bang_bang.t_a, design.rho1, design.rho2);

  const double k = 20.0, M = arm.torque_bound;
  control::BangBangThenPd bang_bang(design.bang_bang.schedule);
  control::DoubleLinePd double_line(k, design.rho1, design.rho2,
                                    design.bang_bang.switching_points[1], y0, M);
  control::SaturatedPd single_line({k, design.rho_single}, M);
  control::SaturatedPd rigid({k, design.rho_rigid}, M);
  control::SaturatedPd optimal_pole(control::optimal_pole_pd(arm).gains(), M);

  control::SimulationOptions options;
  options.duration = 6.0 * design.bang_bang.travel_time;
  std::printf("%-16s %12s %12s\n", "law", "2% t_s [s]", "overshoot %");
  const std::pair<const char*, control::FeedbackLaw*> laws[] = {{"bang-bang", &bang_bang},
                                                                {"double-line PD", &double_line},
                                                                {"single-line PD", &single_line},
                                                                {"rigid PD", &rigid},
                                                                {"optimal-pole PD", &optimal_pole}};
  for (auto [name, law] : laws) {
    const auto result = control::simulate(plant, *law, arm.rest_state(y0), options);
    const auto summary = control::summarize_response(result, plant, 0.0, 0.02);
    std::printf("%-16s %12.6f %12.4f  (%s)\n", name, summary.settling_time,
                summary.overshoot_percent, std::string(to_string(summary.status)).c_str());
  }
  return 0;
}
