#include <string>

#include "fanni_parts.hpp"
#include "mintime/control/bang_bang_then_pd.hpp"
#include "mintime/control/double_line_pd.hpp"
#include "mintime/control/optimal_pole_pd.hpp"
#include "mintime/control/time_optimal_pd.hpp"
#include "response_run.hpp"

namespace mintime::reproduce::fanni {

void flexible_arm(const FanniSettings& s, Reproduction& out) {
  const models::FlexibleArm arm = models::FlexibleArm::from_data(s.arm);
  const models::LinearSystem plant = arm.state_space();
  const Eigen::VectorXd x0 = arm.rest_state(s.y1_0);
  const control::FlexiblePdDesign d = control::design_flexible_pd(arm, s.y1_0);
  const auto& bb = d.bang_bang;
  const double M = arm.torque_bound;

  add_record(out, "flexible: b1^2/b0^2", 4.183, arm.b1 * arm.b1 / (arm.b0 * arm.b0), "-", 0.005);
  add_record(out, "flexible: t_f (eqs 9-10)", 0.1125, bb.travel_time, "s", 0.005,
             "omega = 2 pi P; smallest root of eqs 9-10");
  add_record(out, "flexible: t_a (eqs 9-10)", 3.5e-4, bb.t_a, "s", 0.005);
  add_record(out, "flexible: eq 9 residual", std::nullopt, bb.residual_eq9, "s^2", std::nullopt);
  add_record(out, "flexible: eq 10 residual", std::nullopt, bb.residual_eq10, "-", std::nullopt);
  const double published_points[3][2] = {
      {0.15888, -5.2694}, {0.15708, -5.0445}, {0.15528, -5.2694}};
  for (int i = 0; i < 3; ++i) {
    const std::string name = "flexible: s" + std::to_string(i + 1);
    add_record(out, name + " y1 (eq 14)", published_points[i][0], bb.switching_points[i].y1, "rad",
               0.005);
    add_record(out, name + " y2 (eq 14)", published_points[i][1], bb.switching_points[i].y2,
               "rad/s", 0.005);
  }
  add_record(out, "flexible: rho1 (eq 15)", 124.9, d.rho1, "1/s", 0.005);
  add_record(out, "flexible: rho2 (eq 15)", 33.9, d.rho2, "1/s", 0.005);
  add_record(out, "flexible: rho of the single line", std::nullopt, d.rho_single, "1/s",
             std::nullopt, "slope through the mean of s1, s2, s3");
  add_record(out, "flexible: rho of the rigid PD (eq 3, b = b0^2)", std::nullopt, d.rho_rigid,
             "1/s", std::nullopt);

  control::BangBangThenPd bang_bang(bb.schedule);
  const Response open_loop = run_response(plant, bang_bang, x0, s.flexible_duration, s.band);
  out.series.push_back(response_series("flexible_bang_bang", "flexible arm, multi-switch bang-bang",
                                       open_loop, plant, s.csv_points));
  add_record(out, "flexible: bang-bang 2% t_s", std::nullopt, open_loop.summary.settling_time, "s",
             std::nullopt);

  const double k = s.flexible_k;
  control::DoubleLinePd double_line(k, d.rho1, d.rho2, bb.switching_points[1], s.y1_0, M);
  control::SaturatedPd single_line({k, d.rho_single}, M);
  control::SaturatedPd rigid_pd({k, d.rho_rigid}, M);
  struct Case {
    const char* name;
    const char* quantity;
    double published;
    control::FeedbackLaw* law;
  };
  const Case cases[] = {
      {"flexible_double_line", "Fig 8: double-line PD 2% t_s", 0.1006, &double_line},
      {"flexible_single_line", "Fig 10: single-line PD 2% t_s", 0.1021, &single_line},
      {"flexible_rigid_pd", "Fig 11: rigid PD on the flexible arm 2% t_s", 0.1187, &rigid_pd},
  };
  for (const Case& c : cases) {
    const Response r = run_response(plant, *c.law, x0, s.flexible_duration, s.band);
    add_record(out, c.quantity, c.published, r.summary.settling_time, "s", 0.01,
               "k = " + format_number(k) + ", overshoot " +
                   format_number(r.summary.overshoot_percent, 3) + " %");
    out.series.push_back(response_series(c.name, c.quantity, r, plant, s.csv_points));
  }

  const control::OptimalPolePd pole = control::optimal_pole_pd(arm);
  const control::PdGains g = pole.gains();
  const std::string how = pole.closed_form ? "eqs 17-18" : "triple root, b1^2/b0^2 > 4";
  // The printed k and rho are rounded (the triple root is ill-conditioned: the printed pair puts
  // the poles far from the printed poles), so they are compared through k_p = k rho.
  const std::string rounded = how + "; printed value rounded, compared through k_p";
  add_record(out, "optimal-pole PD: k = k_v", 69.0, g.k, "N m s/rad", std::nullopt, rounded);
  add_record(out, "optimal-pole PD: rho = k_p/k_v", 145.0, g.rho, "1/s", std::nullopt, rounded);
  add_record(out, "optimal-pole PD: k_p = k rho", 69.0 * 145.0, pole.kp, "N m/rad", 0.005,
             "published value is the product of the printed k and rho");
  add_record(out, "optimal-pole PD: fast pole", -834.0, pole.poles[0].real(), "1/s", 0.005);
  add_record(out, "optimal-pole PD: real part of the triple pole", -519.0, pole.poles[2].real(),
             "1/s", 0.005, "published as -519 +- 0.4i and -519");
  control::SaturatedPd optimal_pole_law(g, M);
  const Response r = run_response(plant, optimal_pole_law, x0, s.optimal_pole_duration, s.band);
  add_record(out, "Fig 12: optimal-pole PD 2% t_s", 0.4722, r.summary.settling_time, "s", 0.01,
             "overshoot " + format_number(r.summary.overshoot_percent, 3) + " %");
  out.series.push_back(
      response_series("flexible_optimal_pole", "optimal-pole PD", r, plant, s.csv_points));
}

}  // namespace mintime::reproduce::fanni
