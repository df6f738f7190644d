#include "mintime/reproduce/kim_shin.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "mintime/control/nmtf_simulation.hpp"
#include "mintime/control/time_fuel_switching.hpp"
#include "mintime/models/presets.hpp"
#include "response_run.hpp"

namespace mintime::reproduce {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Table2Case {
  const char* name;
  std::array<double, 3> q0, qf;     // [deg]
  double settling;                  // published [s]
  std::array<double, 3> overshoot;  // published [%]
};
constexpr std::array<Table2Case, 3> kTable2{{
    {"I", {60.0, -80.0, 80.0}, {40.0, -90.0, 90.0}, 0.11, {0.7, 6.5, 3.7}},
    {"II", {45.0, -30.0, 150.0}, {0.0, -60.0, 210.0}, 0.19, {5.0, 0.0, 1.2}},
    {"III", {-45.0, 45.0, 60.0}, {0.0, -45.0, 150.0}, 0.31, {5.2, 5.9, 6.1}},
}};
// Tables 3 and 4 (case II): overshoot per joint [%].
constexpr std::array<std::array<double, 3>, 4> kTable3{
    {{2.2, 0.0, 0.8}, {5.0, 0.0, 1.3}, {6.9, 3.3, 2.0}, {12.2, 3.3, 16.0}}};
constexpr std::array<double, 4> kTable3Lambda{10.0, 100.0, 1000.0, 100000.0};
constexpr std::array<std::array<double, 3>, 5> kTable4{
    {{5.0, 0.0, 1.3}, {5.0, 0.0, 3.9}, {12.6, 0.0, 2.2}, {22.1, 12.0, 27.7}, {25.2, 22.0, 29.7}}};
constexpr std::array<double, 5> kTable4Period{0.001, 0.002, 0.005, 0.01, 0.02};

Eigen::VectorXd radians(const std::array<double, 3>& deg) {
  return Eigen::Vector3d(deg[0] * kDeg, deg[1] * kDeg, deg[2] * kDeg);
}

Eigen::VectorXd puma_upper() {
  return Eigen::Vector3d(300.0, 400.0, 200.0);
}

struct Move {
  control::NmtfRun run;
  double predicted_arrival;  ///< slowest joint's plan at the first sample [s]
};

/// `plant_payload` < 0: the plant carries the controller's payload (the controller knows it).
Move simulate_move(const KimShinSettings& s, const Table2Case& c, double payload, double lambda,
                   double period, double plant_payload = -1.0) {
  const models::SerialChain chain = models::puma600_three_joints(payload);
  const models::SerialChain plant =
      plant_payload < 0.0 ? chain : models::puma600_three_joints(plant_payload);
  control::NmtfSettings ns;
  ns.lambda = lambda;
  ns.eta = s.eta;
  ns.synchronise = s.synchronise;
  ns.hold_position = s.hold_position;
  ns.hold_velocity = s.hold_velocity;
  const Eigen::VectorXd q0 = radians(c.q0), qf = radians(c.qf);
  control::NmtfController controller(chain, -puma_upper(), puma_upper(), qf, ns);
  // The prediction of the first sample, before the move.
  controller.reset(controller.gravity(q0));
  Eigen::VectorXd u(3);
  controller.update(q0, Eigen::VectorXd::Zero(3), u);
  double predicted = 0.0;
  for (int i = 0; i < 3; ++i) predicted = std::max(predicted, controller.joint(i).arrival_time);
  control::NmtfSimulationOptions options;
  options.sampling_period = period;
  options.duration = s.duration;
  options.band = s.band;
  return {control::simulate_nmtf(plant, controller, q0, options), predicted};
}

Series response_series(std::string name, std::string description, const control::NmtfRun& run,
                       int points) {
  Series series{
      std::move(name), std::move(description), {{"t", "q1", "q2", "q3", "u1", "u2", "u3"}, {}}};
  const Trajectory& tr = run.loop.trajectory;
  const double t0 = tr.initial_time(), t1 = tr.final_time();
  for (int k = 0; k < points; ++k) {
    const double t = t0 + (t1 - t0) * k / (points - 1);
    const Eigen::VectorXd x = tr.state(t), u = tr.control(t);
    series.table.add_row({t, x[0] / kDeg, x[1] / kDeg, x[2] / kDeg, u[0], u[1], u[2]});
  }
  return series;
}

std::string settling_note(const KimShinSettings& s) {
  return "last exit from +-" + format_number(100.0 * s.band) +
         " % of each joint's move, max over the joints; dT = " + format_number(s.sampling_period) +
         " s, lambda = " + format_number(s.lambda) + " N m";
}

void table2(const KimShinSettings& s, Reproduction& out) {
  for (const Table2Case& c : kTable2) {
    const Move m = simulate_move(s, c, 0.0, s.lambda, s.sampling_period);
    const std::string tag = std::string("Table 2, case ") + c.name + ": ";
    const control::NmtfRun& r = m.run;
    add_record(out, tag + "settling time", c.settling, r.settling_time, "s", std::nullopt,
               settling_note(s));
    for (int i = 0; i < 3; ++i)
      add_record(out, tag + "overshoot joint " + std::to_string(i + 1), c.overshoot[i],
                 r.overshoot_percent[i], "%", std::nullopt,
                 i == 0 ? "largest excursion past the target, % of the joint's move" : "");
    add_record(out, tag + "predicted arrival at t = 0", std::nullopt, m.predicted_arrival, "s",
               std::nullopt, "slowest joint's closed-form plan on the averaged model");
    add_record(out, tag + "arrival-time spread", std::nullopt,
               r.joint_arrival_time.maxCoeff() - r.joint_arrival_time.minCoeff(), "s", std::nullopt,
               "first entries into the band, latest minus earliest joint");
    add_record(out, tag + "fuel to settle", std::nullopt, r.fuel_to_settle, "N m s", std::nullopt,
               "integral of sum |u_i| dt up to the settling time");
    if (s.minimum_time) {
      const PumaMinimumTime t = puma_minimum_time(radians(c.q0), radians(c.qf));
      const bool ok = t.status == Status::success;
      add_record(
          out, tag + "true minimum time of the move", std::nullopt, ok ? t.final_time : kNaN, "s",
          std::nullopt,
          ok ? "indirect solver, eps = " + format_number(t.eps) + ", " + std::to_string(t.nodes) +
                   " nodes, final-state error " + format_number(t.final_state_error) +
                   "; settling / minimum time = " + format_number(r.settling_time / t.final_time)
             : "not solved: " + t.message);
    }
    out.series.push_back(response_series(std::string("response_case_") + c.name,
                                         std::string("Table 2 case ") + c.name + ", no load", r,
                                         s.csv_points));
  }
  const Move loaded = simulate_move(s, kTable2[1], s.payload, s.lambda, s.sampling_period);
  const std::string tag = "Case II, " + format_number(s.payload) + " kg payload: ";
  add_record(out, tag + "settling time", std::nullopt, loaded.run.settling_time, "s", std::nullopt,
             "payload known to the controller (as in the paper)");
  for (int i = 0; i < 3; ++i)
    add_record(out, tag + "overshoot joint " + std::to_string(i + 1), std::nullopt,
               loaded.run.overshoot_percent[i], "%", std::nullopt, "");
  const Move unknown = simulate_move(s, kTable2[1], 0.0, s.lambda, s.sampling_period, s.payload);
  const std::string tag_u =
      "Case II, " + format_number(s.payload) + " kg payload unknown to the controller: ";
  add_record(out, tag_u + "settling time", std::nullopt, unknown.run.settling_time, "s",
             std::nullopt, "model error: the controller's model has no payload");
  for (int i = 0; i < 3; ++i)
    add_record(out, tag_u + "overshoot joint " + std::to_string(i + 1), std::nullopt,
               unknown.run.overshoot_percent[i], "%", std::nullopt, "");
  out.series.push_back(response_series("response_case_II_loaded",
                                       "Table 2 case II with the maximum payload", loaded.run,
                                       s.csv_points));
}

void table3(const KimShinSettings& s, Reproduction& out) {
  for (std::size_t k = 0; k < s.table3_lambdas.size(); ++k) {
    const double lambda = s.table3_lambdas[k];
    const Move m = simulate_move(s, kTable2[1], 0.0, lambda, s.sampling_period);
    const std::string tag = "Table 3, lambda = " + format_number(lambda) + ": ";
    std::optional<double> published[3];
    for (std::size_t j = 0; j < kTable3Lambda.size(); ++j)
      if (kTable3Lambda[j] == lambda)
        for (int i = 0; i < 3; ++i) published[i] = kTable3[j][i];
    for (int i = 0; i < 3; ++i)
      add_record(out, tag + "overshoot joint " + std::to_string(i + 1), published[i],
                 m.run.overshoot_percent[i], "%", std::nullopt, i == 0 ? "case II, no load" : "");
    add_record(out, tag + "settling time", std::nullopt, m.run.settling_time, "s", std::nullopt);
    add_record(out, tag + "predicted arrival at t = 0", std::nullopt, m.predicted_arrival, "s",
               std::nullopt);
    add_record(out, tag + "fuel to settle", std::nullopt, m.run.fuel_to_settle, "N m s",
               std::nullopt);
  }
  // The time-optimal limit for comparison: lambda so large that no coasting is left.
  const Move limit = simulate_move(s, kTable2[1], 0.0, 1e9, s.sampling_period);
  add_record(out, "Table 3, lambda = 1e9 (time-optimal limit): predicted arrival at t = 0",
             std::nullopt, limit.predicted_arrival, "s", std::nullopt);
  add_record(out, "Table 3, lambda = 1e9 (time-optimal limit): settling time", std::nullopt,
             limit.run.settling_time, "s", std::nullopt);
}

void table4(const KimShinSettings& s, Reproduction& out) {
  for (std::size_t k = 0; k < s.table4_periods.size(); ++k) {
    const double period = s.table4_periods[k];
    const Move m = simulate_move(s, kTable2[1], 0.0, s.lambda, period);
    const std::string tag = "Table 4, dT = " + format_number(period) + " s: ";
    std::optional<double> published[3];
    for (std::size_t j = 0; j < kTable4Period.size(); ++j)
      if (kTable4Period[j] == period)
        for (int i = 0; i < 3; ++i) published[i] = kTable4[j][i];
    for (int i = 0; i < 3; ++i)
      add_record(out, tag + "overshoot joint " + std::to_string(i + 1), published[i],
                 m.run.overshoot_percent[i], "%", std::nullopt, i == 0 ? "case II, no load" : "");
    add_record(out, tag + "settling time", std::nullopt, m.run.settling_time, "s", std::nullopt,
               std::isfinite(m.run.settling_time)
                   ? ""
                   : "not settled: still outside the band at the end of the run (the sampled "
                     "loop circles the target more widely than the band)");
    out.series.push_back(response_series("response_case_II_dT_" + format_number(period),
                                         "case II, dT = " + format_number(period) + " s", m.run,
                                         s.csv_points));
  }
}

/// Figs 1-3: the switching curves of the three cases for a unit joint (alpha = 1, |u| <= 1) and
/// a few optimal paths.
void switching_curves(Reproduction& out) {
  struct Figure {
    const char* name;
    control::TimeFuelProblem problem;
  };
  const std::array<Figure, 3> figures{{{"A", {1.0, 0.2, -1.0, 1.0, 0.6}},
                                       {"B", {1.0, 0.5, -1.0, 1.0, 0.2}},
                                       {"C", {1.0, -0.5, -1.0, 1.0, 0.2}}}};
  const auto value = [](double k, double v) { return std::isfinite(k) ? k * v * v : kNaN; };
  for (const Figure& f : figures) {
    const control::TimeFuelSwitchingLaw law(f.problem);
    const auto c = law.curves();
    Series curves{std::string("switching_curves_") + f.name,
                  std::string("Fig. ") +
                      (f.name[0] == 'A'   ? "1"
                       : f.name[0] == 'B' ? "2"
                                          : "3") +
                      ": switching curves z_p = k z_v^2 of case " + f.name,
                  {{"z_v", "final_plus", "final_minus", "coast", "inner"}, {}}};
    for (int k = 0; k <= 200; ++k) {
      const double v = -2.0 + 4.0 * k / 200.0;
      const bool neg = v < 0.0;
      curves.table.add_row({v, neg || v == 0.0 ? value(c.final_plus, v) : kNaN,
                            !neg ? value(c.final_minus, v) : kNaN,
                            value(neg ? c.coast_start_neg : c.coast_start_pos, v),
                            value(neg ? c.inner_neg : c.inner_pos, v)});
    }
    out.series.push_back(std::move(curves));
    Series paths{std::string("switching_paths_") + f.name,
                 std::string("optimal paths of case ") + f.name,
                 {{"path", "t", "z_p", "z_v", "u"}, {}}};
    const std::array<std::array<double, 2>, 6> starts{
        {{1.5, 0.0}, {-1.5, 0.0}, {0.8, -1.6}, {-0.8, 1.6}, {0.2, 1.4}, {-0.3, -1.4}}};
    for (std::size_t p = 0; p < starts.size(); ++p) {
      double zp = starts[p][0], zv = starts[p][1], t = 0.0;
      const control::TimeFuelPlan plan = law.plan(zp, zv);
      paths.table.add_row({double(p), t, zp, zv, plan.count ? plan.arcs[0].u : 0.0});
      for (int a = 0; a < plan.count; ++a) {
        const double acc = f.problem.alpha * plan.arcs[a].u + f.problem.beta;
        for (int k = 1; k <= 40; ++k) {
          const double h = plan.arcs[a].duration * k / 40.0;
          paths.table.add_row(
              {double(p), t + h, zp + zv * h + 0.5 * acc * h * h, zv + acc * h, plan.arcs[a].u});
        }
        zp +=
            zv * plan.arcs[a].duration + 0.5 * acc * plan.arcs[a].duration * plan.arcs[a].duration;
        zv += acc * plan.arcs[a].duration;
        t += plan.arcs[a].duration;
      }
    }
    out.series.push_back(std::move(paths));
  }
}

}  // namespace

Reproduction reproduce_kim_shin(const KimShinSettings& settings) {
  Reproduction out;
  out.paper = "kim-shin";
  out.title =
      "Kim, Shin (1985), Suboptimal control of industrial manipulators with a weighted minimum "
      "time-fuel criterion";
  table2(settings, out);
  table3(settings, out);
  table4(settings, out);
  switching_curves(out);
  return out;
}

}  // namespace mintime::reproduce
