#include <array>
#include <cmath>
#include <string>

#include "fanni_parts.hpp"
#include "mintime/control/bang_bang_then_pd.hpp"
#include "mintime/control/gain_tuning.hpp"
#include "mintime/control/time_optimal_pd.hpp"
#include "mintime/ocp/rigid_time_optimal.hpp"
#include "response_run.hpp"

namespace mintime::reproduce::fanni {
namespace {

struct Table1Column {
  double band;
  const char* label;
  const char* file;                       // series name suffix
  double k, rho, ts, ts_time_optimal_pd;  // published
};
constexpr std::array<Table1Column, 3> kTable1{{
    {0.02, "2%", "2pct", 225.0, 1.455, 2.457, 2.544},
    {0.01, "1%", "1pct", 238.1044, 1.4337, 2.56, 2.623},
    {0.005, "0.5%", "0p5pct", 224.6965, 1.4232, 2.636, 2.676},
}};

}  // namespace

void rigid_servo(const FanniSettings& s, Reproduction& out) {
  const models::DoubleIntegrator servo{s.rigid_gain, s.rigid_bound};
  const models::LinearSystem plant = servo.state_space();
  const Eigen::VectorXd x0 = Eigen::Vector2d(s.rigid_x1_0, 0.0);
  const auto optimal = ocp::rigid_rest_to_rest(servo, s.rigid_x1_0);
  const double rho = control::rigid_time_optimal_rho(servo.gain, servo.input_bound, s.rigid_x1_0);

  add_record(out, "rigid: rho (eq 3)", 1.414, rho, "1/s", 0.005);
  add_record(out, "rigid: bang-bang travel time t_f (eq 6)", std::nullopt, optimal.travel_time, "s",
             std::nullopt, "2 sqrt(|x1_0|/(b M)); the equation is missing from the text");

  control::BangBangThenPd bang_bang(optimal.schedule);
  const Response open_loop = run_response(plant, bang_bang, x0, s.rigid_duration, s.band);
  out.series.push_back(response_series("rigid_bang_bang", "rigid servo, open-loop bang-bang",
                                       open_loop, plant, s.csv_points));
  for (double k : {s.rigid_k_high, s.rigid_k_low}) {
    control::SaturatedPd pd({k, rho}, servo.input_bound);
    const Response r = run_response(plant, pd, x0, s.rigid_duration, s.band);
    const std::string name = "rigid_pd_k" + std::to_string(static_cast<int>(k));
    out.series.push_back(response_series(
        name, "rigid servo, time-optimal PD, k = " + format_number(k), r, plant, s.csv_points));
  }

  const double penalty = 2.0 * s.rigid_duration;
  for (const Table1Column& column : kTable1) {
    const auto settle = [&](const control::PdGains& gains) {
      control::SaturatedPd pd(gains, servo.input_bound);
      return settling_or(run_response(plant, pd, x0, s.rigid_duration, column.band), penalty);
    };
    const std::string tag = std::string("Table 1, ") + column.label + ": ";
    const control::PdGains time_optimal{s.rigid_k_high, rho};
    add_record(out, tag + "t_s of time-optimal PD (k = 300)", column.ts_time_optimal_pd,
               settle(time_optimal), "s", 0.01);
    add_record(out, tag + "t_s at the published optimal gains", column.ts,
               settle({column.k, column.rho}), "s", std::nullopt,
               "our simulation at the paper's gains (checks the settling-time definition)");
    if (!s.tune_gains) continue;
    const control::TuningResult tuned = control::tune_pd_gains(settle, time_optimal);
    add_record(out, tag + "optimal k", column.k, tuned.gains.k, "-", std::nullopt,
               "flat optimum: tested as t_s(our gains) <= t_s(published gains)");
    add_record(out, tag + "optimal rho", column.rho, tuned.gains.rho, "1/s", 0.01);
    add_record(out, tag + "optimal t_s", column.ts, tuned.objective, "s", 0.01,
               "Subplex from the time-optimal PD gains, " + std::to_string(tuned.evaluations) +
                   " simulations");
    control::SaturatedPd pd(tuned.gains, servo.input_bound);
    const Response r = run_response(plant, pd, x0, s.rigid_duration, column.band);
    out.series.push_back(response_series(std::string("rigid_optimal_") + column.file,
                                         tag + "tuned PD", r, plant, s.csv_points));
  }
}

}  // namespace mintime::reproduce::fanni
