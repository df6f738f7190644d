// Measures closed-loop simulations of paper 003's flexible arm (J = 0.151, P = 211.5 Hz,
// Z = 92.9 Hz, M = 15 N m) from rest at y1 = pi/10 to settling, each including the 2 % settling
// time: double-line PD (continuous and sampled at 1e-4 s), single-line PD and open-loop bang-bang;
// and one Subplex tuning of bang-bang-then-PD gains for settling time under a 5 % error in b0.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "mintime/control/bang_bang_then_pd.hpp"
#include "mintime/control/closed_loop.hpp"
#include "mintime/control/double_line_pd.hpp"
#include "mintime/control/gain_tuning.hpp"
#include "mintime/control/response_summary.hpp"
#include "mintime/control/time_optimal_pd.hpp"

namespace {

using namespace mintime;

constexpr double y1_0 = std::numbers::pi / 10;
constexpr double k = 125.0;
constexpr double duration = 0.4;
constexpr double band = 0.02;

const models::FlexibleArm& arm() {
  static const models::FlexibleArm a = models::FlexibleArm::from_data({0.151, 211.5, 92.9, 15.0});
  return a;
}

const control::FlexiblePdDesign& design() {
  static const control::FlexiblePdDesign d = control::design_flexible_pd(arm(), y1_0);
  return d;
}

struct Run {
  control::ClosedLoopResult result;
  control::ResponseSummary summary;
};

Run run(const models::ControlledSystem& plant, control::FeedbackLaw& law, const Eigen::VectorXd& x0,
        double sampling_period = 0.0) {
  control::SimulationOptions options;
  options.duration = duration;
  options.sampling_period = sampling_period;
  options.integrator.absolute_tolerance = 1e-10;
  options.integrator.relative_tolerance = 1e-10;
  Run r{control::simulate(plant, law, x0, options), {}};
  r.summary = control::summarize_response(r.result, plant, 0.0, band);
  return r;
}

void simulate_to_settling(benchmark::State& state, control::FeedbackLaw& law,
                          double sampling_period = 0.0) {
  const models::LinearSystem plant = arm().state_space();
  const Eigen::VectorXd x0 = arm().rest_state(y1_0);
  Run r;
  for (auto _ : state) {
    r = run(plant, law, x0, sampling_period);
    benchmark::DoNotOptimize(r);
  }
  state.counters["settling_time_s"] = r.summary.settling_time;
  state.counters["steps"] = static_cast<double>(r.result.steps);
}

control::DoubleLinePd double_line() {
  const auto& d = design();
  return {k, d.rho1, d.rho2, d.bang_bang.switching_points[1], y1_0, arm().torque_bound};
}

void BM_DoubleLinePd(benchmark::State& state) {
  control::DoubleLinePd law = double_line();
  simulate_to_settling(state, law);
}

void BM_DoubleLinePdSampled(benchmark::State& state) {
  control::DoubleLinePd law = double_line();
  simulate_to_settling(state, law, 1e-4);
}

void BM_SingleLinePd(benchmark::State& state) {
  control::SaturatedPd law({k, design().rho_single}, arm().torque_bound);
  simulate_to_settling(state, law);
}

void BM_BangBang(benchmark::State& state) {
  control::BangBangThenPd law(design().bang_bang.schedule);
  simulate_to_settling(state, law);
}

// As the reproduction's Table 2: nominal schedule, PD from 0.9 t_f, plant b0 off by +5 %.
void BM_TuneBangBangThenPd(benchmark::State& state) {
  const auto& d = design();
  models::FlexibleArm actual = arm();
  actual.b0 *= 1.05;
  const models::LinearSystem plant = actual.state_space();
  const Eigen::VectorXd x0 = actual.rest_state(y1_0);
  const double handover = 0.9 * d.bang_bang.travel_time;
  const auto settling = [&](const control::PdGains& gains) {
    control::BangBangThenPd law(d.bang_bang.schedule, handover,
                                control::SaturatedPd(gains, actual.torque_bound));
    const Run r = run(plant, law, x0);
    const double t = r.summary.settling_time;
    return std::isfinite(t) && r.result.status == Status::success ? t : 2.0 * duration;
  };
  control::TuningResult tuned;
  for (auto _ : state) {
    tuned = control::tune_pd_gains(settling, {k, d.rho1});
    benchmark::DoNotOptimize(tuned);
  }
  state.counters["evaluations"] = tuned.evaluations;
  state.counters["settling_time_s"] = tuned.objective;
}

}  // namespace

BENCHMARK(BM_DoubleLinePd);
BENCHMARK(BM_SingleLinePd);
BENCHMARK(BM_BangBang);
BENCHMARK(BM_DoubleLinePdSampled);
BENCHMARK(BM_TuneBangBangThenPd)->Unit(benchmark::kMillisecond);
