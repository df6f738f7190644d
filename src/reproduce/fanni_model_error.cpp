#include <string>

#include "fanni_parts.hpp"
#include "mintime/control/bang_bang_then_pd.hpp"
#include "mintime/control/double_line_pd.hpp"
#include "mintime/control/gain_tuning.hpp"
#include "mintime/control/optimal_pole_pd.hpp"
#include "mintime/control/time_optimal_pd.hpp"
#include "response_run.hpp"

namespace mintime::reproduce::fanni {
namespace {

/// The plant the controllers do not know: b0 off by `error`, b1 and omega as designed.
models::FlexibleArm perturbed(const models::FlexibleArm& nominal, double error) {
  models::FlexibleArm arm = nominal;
  arm.b0 *= 1.0 + error;
  return arm;
}

std::string percent(double fraction) {
  return std::to_string(static_cast<int>(100 * fraction + 0.5));
}

}  // namespace

void model_error(const FanniSettings& s, Reproduction& out) {
  const models::FlexibleArm nominal = models::FlexibleArm::from_data(s.arm);
  const control::FlexiblePdDesign d = control::design_flexible_pd(nominal, s.y1_0);
  const double M = nominal.torque_bound, k = s.flexible_k;
  const models::FlexibleArm actual = perturbed(nominal, s.b0_error);
  const models::LinearSystem plant = actual.state_space();
  const Eigen::VectorXd x0 = actual.rest_state(s.y1_0);
  const std::string error_note = "plant b0 +" + percent(s.b0_error) + " %";

  control::DoubleLinePd double_line(k, d.rho1, d.rho2, d.bang_bang.switching_points[1], s.y1_0, M);
  control::SaturatedPd single_line({k, d.rho_single}, M);
  control::SaturatedPd optimal_pole(control::optimal_pole_pd(nominal).gains(), M);
  const Response r_double = run_response(plant, double_line, x0, s.flexible_duration, s.band);
  const Response r_single = run_response(plant, single_line, x0, s.flexible_duration, s.band);
  const Response r_pole = run_response(plant, optimal_pole, x0, s.optimal_pole_duration, s.band);
  add_record(out, "Table 2: double-line PD 2% t_s", 0.1188, r_double.summary.settling_time, "s",
             0.01, error_note);
  add_record(out, "Table 2: single-line PD 2% t_s", 0.1309, r_single.summary.settling_time, "s",
             0.01, error_note);
  add_record(out, "Table 2: optimal-pole PD ([5]) 2% t_s", 0.4146, r_pole.summary.settling_time,
             "s", 0.01, error_note);
  out.series.push_back(response_series("error_double_line", "Table 2: double-line PD", r_double,
                                       plant, s.csv_points));
  out.series.push_back(response_series("error_single_line", "Table 2: single-line PD", r_single,
                                       plant, s.csv_points));
  out.series.push_back(response_series("error_optimal_pole", "Table 2: optimal-pole PD", r_pole,
                                       plant, s.csv_points));

  // Bang-bang (nominal schedule) then PD after a fraction of t_f, gains tuned for settling time.
  const double handover = s.handover_fraction * d.bang_bang.travel_time;
  const double penalty = 2.0 * s.flexible_duration;
  const auto bang_bang_then_pd = [&](const control::PdGains& gains) {
    control::BangBangThenPd law(d.bang_bang.schedule, handover, control::SaturatedPd(gains, M));
    return run_response(plant, law, x0, s.flexible_duration, s.band);
  };
  const control::PdGains published_gains{38.4025, 134.5193};
  add_record(out, "Table 2: bang-bang + PD 2% t_s at the published gains", 0.1349,
             bang_bang_then_pd(published_gains).summary.settling_time, "s", std::nullopt,
             error_note + ", k = 38.4025, rho = 134.5193");
  if (s.tune_gains) {
    const auto settle = [&](const control::PdGains& g) {
      return settling_or(bang_bang_then_pd(g), penalty);
    };
    const control::TuningResult tuned = control::tune_pd_gains(settle, {k, d.rho1});
    add_record(out, "Table 2: bang-bang + PD tuned k", 38.4025, tuned.gains.k, "-", std::nullopt,
               "flat optimum: tested as t_s(our gains) <= t_s(published gains)");
    add_record(out, "Table 2: bang-bang + PD tuned rho", 134.5193, tuned.gains.rho, "1/s",
               std::nullopt,
               "t_s is flat along a ridge whose rho grows with k: compare at fixed k");
    add_record(out, "Table 2: bang-bang + PD ([6,8]) 2% t_s", 0.1349, tuned.objective, "s", 0.01,
               "Subplex from (k, rho1), " + std::to_string(tuned.evaluations) + " simulations");
    // t_s is flat along a ridge in (k, rho); at the published k the best rho is well defined.
    control::TuningOptions rho_only;
    rho_only.tune_k = false;
    const control::TuningResult at_k =
        control::tune_pd_gains(settle, {published_gains.k, d.rho1}, rho_only);
    add_record(out, "Table 2: bang-bang + PD tuned rho at the published k", 134.5193,
               at_k.gains.rho, "1/s", 0.01, "rho alone, from rho1, k = 38.4025");
    out.series.push_back(response_series("error_bang_bang_pd", "Table 2: bang-bang then PD",
                                         bang_bang_then_pd(tuned.gains), plant, s.csv_points));
  }

  // Fig 14: double-line PD under growing error in b0.
  const double t_nominal = run_response(nominal.state_space(), double_line,
                                        nominal.rest_state(s.y1_0), s.flexible_duration, s.band)
                               .summary.settling_time;
  for (double error : s.fig14_b0_errors) {
    const models::FlexibleArm arm = perturbed(nominal, error);
    const models::LinearSystem p = arm.state_space();
    const Response r =
        run_response(p, double_line, arm.rest_state(s.y1_0), s.flexible_duration, s.band);
    const double increase = 100.0 * (r.summary.settling_time / t_nominal - 1.0);
    std::optional<double> published;
    if (error == 0.10) published = 5.0;
    if (error == 0.30) published = 18.0;
    add_record(out, "Fig 14: t_s increase, plant b0 +" + percent(error) + " %", published, increase,
               "%", std::nullopt, "relative to the error-free double-line t_s");
    out.series.push_back(response_series("fig14_b0_plus" + percent(error),
                                         "double-line PD, plant b0 +" + percent(error) + " %", r, p,
                                         s.csv_points));
  }
}

}  // namespace mintime::reproduce::fanni
