// The NMTF controller of paper 002 on the PUMA 600's first three joints: one controller update
// (model evaluation, averaging, synchronisation, switching curves), the switching law alone, and
// one whole simulated move (case II of Table 2, 1 ms sampling, 0.6 s).
#include <benchmark/benchmark.h>

#include <numbers>

#include "mintime/control/nmtf_simulation.hpp"
#include "mintime/control/time_fuel_switching.hpp"
#include "mintime/models/presets.hpp"

namespace {

using namespace mintime;
constexpr double kDeg = std::numbers::pi / 180.0;

const Eigen::VectorXd& upper() {
  static const Eigen::VectorXd u = Eigen::Vector3d(300.0, 400.0, 200.0);
  return u;
}

void BM_NmtfUpdate(benchmark::State& state) {
  const bool synchronise = state.range(0) != 0;
  const models::SerialChain chain = models::puma600_three_joints();
  control::NmtfSettings settings;
  settings.synchronise = synchronise;
  const Eigen::VectorXd target = Eigen::Vector3d(0.0, -60.0 * kDeg, 210.0 * kDeg);
  control::NmtfController controller(chain, -upper(), upper(), target, settings);
  const Eigen::VectorXd q = Eigen::Vector3d(30.0 * kDeg, -45.0 * kDeg, 170.0 * kDeg);
  Eigen::VectorXd dq = Eigen::Vector3d(-3.0, -1.5, 4.0), u(3);
  controller.reset(controller.gravity(q));
  controller.update(q, dq, u);  // warm start of the synchronisation, as in a running loop
  for (auto _ : state) {
    controller.update(q, dq, u);
    benchmark::DoNotOptimize(u.data());
  }
  state.SetLabel(synchronise ? "3 joints, synchronised" : "3 joints, no synchronisation");
}
BENCHMARK(BM_NmtfUpdate)->Arg(0)->Arg(1);

void BM_TimeFuelLaw(benchmark::State& state) {
  const control::TimeFuelProblem problem{0.4, 30.0, -400.0, 400.0, 100.0};
  double zp = 0.3, zv = -1.0, sum = 0.0;
  for (auto _ : state) {
    const control::TimeFuelSwitchingLaw law(problem);
    sum += law.control(zp, zv);
    zp += 1e-9;
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel("construct + control, one joint");
}
BENCHMARK(BM_TimeFuelLaw);

void BM_NmtfMove(benchmark::State& state) {
  const models::SerialChain chain = models::puma600_three_joints();
  const Eigen::VectorXd q0 = Eigen::Vector3d(45.0 * kDeg, -30.0 * kDeg, 150.0 * kDeg);
  const Eigen::VectorXd target = Eigen::Vector3d(0.0, -60.0 * kDeg, 210.0 * kDeg);
  control::NmtfSettings settings;
  settings.hold_position = 1e-3;
  settings.hold_velocity = 0.2;
  control::NmtfController controller(chain, -upper(), upper(), target, settings);
  control::NmtfSimulationOptions options;
  options.duration = 0.6;
  for (auto _ : state) {
    const control::NmtfRun run = control::simulate_nmtf(chain, controller, q0, options);
    benchmark::DoNotOptimize(run.settling_time);
  }
  state.SetLabel("case II, dT = 1 ms, 0.6 s simulated, tolerance 1e-10");
}
BENCHMARK(BM_NmtfMove)->Unit(benchmark::kMillisecond);

}  // namespace
