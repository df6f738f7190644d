#include "mintime/control/nmtf_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mintime/control/response_metrics.hpp"
#include "mintime/core/error.hpp"
#include "mintime/models/arm_plant.hpp"

namespace mintime::control {

NmtfFeedback::NmtfFeedback(NmtfController& controller, Eigen::VectorXd initial_input)
    : controller_(controller), initial_input_(std::move(initial_input)) {
  check::size("NmtfFeedback initial_input", controller_.dof(), initial_input_.size());
}

void NmtfFeedback::control(double, const Eigen::Ref<const Eigen::VectorXd>& y,
                           Eigen::Ref<Eigen::VectorXd> u) const {
  const int n = controller_.dof();
  controller_.update(y.head(n), y.segment(n, n), u);
}

ode::IntegratorOptions NmtfSimulationOptions::default_integrator() {
  ode::IntegratorOptions o;
  o.absolute_tolerance = 1e-10;
  o.relative_tolerance = 1e-10;
  return o;
}

void NmtfSimulationOptions::validate() const {
  check::positive("NmtfSimulationOptions.sampling_period [s]", sampling_period);
  check::positive("NmtfSimulationOptions.duration [s]", duration);
  if (!(band > 0.0 && band < 1.0))
    throw InvalidArgument("NmtfSimulationOptions.band [-]: expected in (0, 1), got " +
                          std::to_string(band));
  check::positive("NmtfSimulationOptions.band_floor [rad]", band_floor);
  if (sampling_period > duration)
    throw InvalidArgument("NmtfSimulationOptions.sampling_period [s]: expected <= duration (" +
                          std::to_string(duration) + "), got " + std::to_string(sampling_period));
  ode::validate(integrator);
}

NmtfRun simulate_nmtf(const models::SerialChain& plant_chain, NmtfController& controller,
                      const Eigen::VectorXd& q_initial, const NmtfSimulationOptions& options) {
  options.validate();
  const int n = controller.dof();
  check::size("simulate_nmtf plant dof", n, plant_chain.dof());
  check::size("simulate_nmtf q_initial", n, q_initial.size());
  for (int i = 0; i < n; ++i) check::finite("simulate_nmtf q_initial [rad]", q_initial[i]);

  const models::ArmPlant plant(models::ArmDynamics(plant_chain, {}, models::ArmStateForm::torque));
  NmtfFeedback feedback(controller, controller.gravity(q_initial));
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * n);
  x0.head(n) = q_initial;

  SimulationOptions sim;
  sim.duration = options.duration;
  sim.sampling_period = options.sampling_period;
  sim.integrator = options.integrator;
  NmtfRun run;
  run.loop = simulate(plant, feedback, x0, sim);
  run.authority_limited_samples = controller.authority_limited_samples();
  run.move = controller.q_target() - q_initial;
  run.overshoot_percent.setConstant(n, 0.0);
  run.joint_settling_time.setConstant(n, 0.0);
  run.fuel.setConstant(n, 0.0);
  run.joint_arrival_time.setConstant(n, std::numeric_limits<double>::quiet_NaN());

  const Trajectory& trajectory = run.loop.trajectory;
  for (std::size_t k = 0; k < trajectory.size() && run.finite; ++k)
    run.finite = trajectory.state_at(k).allFinite() && trajectory.control_at(k).allFinite();
  if (!run.finite || trajectory.size() < 2) {
    run.settling_time = std::numeric_limits<double>::quiet_NaN();
    run.final_error = std::numeric_limits<double>::infinity();
    if (run.loop.status == Status::success) run.loop.status = Status::numerical_failure;
    return run;
  }
  const double t_end = trajectory.final_time();
  for (int i = 0; i < n; ++i) {
    const double scale = std::max(std::abs(run.move[i]), options.band_floor);
    const ScalarSignal signal = ScalarSignal::output(trajectory, plant, i);
    const double target = controller.q_target()[i];
    run.overshoot_percent[i] = std::abs(run.move[i]) > 1e-12
                                   ? overshoot_percent(signal, target, run.move[i])
                                   : std::numeric_limits<double>::quiet_NaN();
    run.joint_settling_time[i] = settling_time(signal, target, scale, options.band);
    run.fuel[i] = control_effort(trajectory, i).integral;
    const double band = options.band * std::abs(scale);
    for (std::size_t k = 0; k < trajectory.size(); ++k) {
      if (std::isnan(run.joint_arrival_time[i]) &&
          std::abs(trajectory.state_at(k)[i] - target) <= band)
        run.joint_arrival_time[i] = trajectory.time(k);
      if (trajectory.time(k) < 0.9 * t_end) continue;
      run.final_error =
          std::max(run.final_error, std::abs(trajectory.state_at(k)[i] - target) / std::abs(scale));
    }
  }
  run.settling_time = run.joint_settling_time.maxCoeff();
  if (run.joint_settling_time.hasNaN())
    run.settling_time = std::numeric_limits<double>::quiet_NaN();
  run.fuel_total = run.fuel.sum();
  // The hold is piecewise constant between nodes (each sample starts a node with its input).
  run.fuel_to_settle = std::isfinite(run.settling_time) ? 0.0 : run.settling_time;
  for (std::size_t k = 0; k + 1 < trajectory.size() && std::isfinite(run.settling_time); ++k) {
    const double t0 = trajectory.time(k), t1 = std::min(trajectory.time(k + 1), run.settling_time);
    if (t1 <= t0) continue;
    run.fuel_to_settle += trajectory.control_at(k).cwiseAbs().sum() * (t1 - t0);
  }
  return run;
}

}  // namespace mintime::control
