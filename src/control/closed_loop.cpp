#include "mintime/control/closed_loop.hpp"

#include <cmath>
#include <sstream>

#include "mintime/core/error.hpp"
#include "mintime/ode/dense_integrator.hpp"

namespace mintime::control {
namespace {

void validate(const models::ControlledSystem& plant, const FeedbackLaw& law,
              const Eigen::Ref<const Eigen::VectorXd>& x0, const SimulationOptions& options) {
  check::size("simulate x0", plant.state_dim(), x0.size());
  check::size("simulate law input_dim", plant.input_dim(), law.input_dim());
  if (plant.output_dim() < law.required_outputs())
    throw InvalidArgument("simulate: the law reads " + std::to_string(law.required_outputs()) +
                          " outputs, the plant has " + std::to_string(plant.output_dim()));
  for (int i = 0; i < x0.size(); ++i) check::finite("simulate x0", x0[i]);
  check::positive("SimulationOptions.duration [s]", options.duration);
  check::non_negative("SimulationOptions.sampling_period [s]", options.sampling_period);
  if (options.max_mode_switches < 0)
    throw InvalidArgument("SimulationOptions.max_mode_switches: expected >= 0");
  ode::validate(options.integrator);
}

/// The plant and law wired together, with scratch vectors sized once.
class Loop {
 public:
  Loop(const models::ControlledSystem& plant, FeedbackLaw& law)
      : plant_(plant),
        law_(law),
        y_(plant.output_dim()),
        u_(plant.input_dim()),
        dx_(plant.state_dim()),
        trajectory_(plant.state_dim(), plant.input_dim()) {}

  const Eigen::VectorXd& output(const Eigen::Ref<const Eigen::VectorXd>& x) {
    plant_.output(x, y_);
    return y_;
  }
  /// Feedback evaluated now.
  const Eigen::VectorXd& feedback(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
    law_.control(t, output(x), u_);
    return u_;
  }
  void rates(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
             const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> dxdt) const {
    plant_.dynamics(t, x, u, dxdt);
  }
  void record(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
              const Eigen::Ref<const Eigen::VectorXd>& u) {
    plant_.dynamics(t, x, u, dx_);
    trajectory_.append(t, x, dx_, u);
  }
  /// Advances the law's mode while its switching function says the mode is over.
  long settle_modes(double t, const Eigen::Ref<const Eigen::VectorXd>& x, long budget) {
    long switches = 0;
    while (switches <= budget &&
           law_.mode_switch(t, output(x)) <= 0.0) {  // budget + 1 flags excess
      law_.advance_mode();
      ++switches;
    }
    return switches;
  }
  FeedbackLaw& law() { return law_; }
  Trajectory& trajectory() { return trajectory_; }

 private:
  const models::ControlledSystem& plant_;
  FeedbackLaw& law_;
  Eigen::VectorXd y_, u_, dx_;
  Trajectory trajectory_;
};

std::string stopped_at(const char* what, double t) {
  std::ostringstream message;
  message.precision(17);
  message << what << " at t = " << t << " s";
  return message.str();
}

void run_continuous(const models::ControlledSystem& plant, Loop& loop, Eigen::VectorXd x,
                    const SimulationOptions& options, ClosedLoopResult& result) {
  ode::DenseIntegrator integrator(
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& xs, Eigen::Ref<Eigen::VectorXd> dx) {
        loop.rates(t, xs, loop.feedback(t, xs), dx);
      },
      plant.state_dim(), options.integrator);
  const ode::Event mode_event{[&](double t, const Eigen::Ref<const Eigen::VectorXd>& xs) {
                                return loop.law().mode_switch(t, loop.output(xs));
                              },
                              ode::Crossing::falling};
  const auto observer = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& xs) {
    loop.record(t, xs, loop.feedback(t, xs));
  };

  double t = 0.0;
  result.mode_switches += loop.settle_modes(t, x, options.max_mode_switches);
  if (result.mode_switches > options.max_mode_switches) {
    result.status = Status::max_iterations;
    result.message = stopped_at("too many mode switches (chattering law?)", t);
    return;
  }
  loop.record(t, x, loop.feedback(t, x));
  while (t < options.duration) {
    integrator.initialize(t, x);
    const ode::RunResult run = integrator.run(options.duration, {&mode_event, 1}, observer);
    result.steps += run.steps;
    t = integrator.time();
    x = integrator.state();
    if (run.status != Status::success) {
      result.status = run.status;
      result.message = stopped_at("integration failed", t);
      return;
    }
    if (run.event < 0) break;
    loop.law().advance_mode();
    result.mode_switches += 1 + loop.settle_modes(t, x, options.max_mode_switches);
    if (result.mode_switches > options.max_mode_switches) {
      result.status = Status::max_iterations;
      result.message = stopped_at("too many mode switches (chattering law?)", t);
      return;
    }
    loop.record(t, x, loop.feedback(t, x));  // the jump of u at the switch
  }
}

void run_sampled(const models::ControlledSystem& plant, Loop& loop, Eigen::VectorXd x,
                 const SimulationOptions& options, ClosedLoopResult& result) {
  Eigen::VectorXd held(plant.input_dim());
  ode::DenseIntegrator integrator(
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& xs, Eigen::Ref<Eigen::VectorXd> dx) {
        loop.rates(t, xs, held, dx);
      },
      plant.state_dim(), options.integrator);
  const auto observer = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& xs) {
    loop.record(t, xs, held);
  };
  const double period = options.sampling_period;
  for (long k = 0;; ++k) {
    const double t = k * period;
    if (t >= options.duration) break;
    result.mode_switches += loop.settle_modes(t, x, options.max_mode_switches);
    if (result.mode_switches > options.max_mode_switches) {
      result.status = Status::max_iterations;
      result.message = stopped_at("too many mode switches (chattering law?)", t);
      return;
    }
    held = loop.feedback(t, x);
    loop.record(t, x, held);
    integrator.initialize(t, x);
    const ode::RunResult run =
        integrator.run(std::min((k + 1) * period, options.duration), {}, observer);
    result.steps += run.steps;
    x = integrator.state();
    if (run.status != Status::success) {
      result.status = run.status;
      result.message = stopped_at("integration failed", integrator.time());
      return;
    }
  }
}

}  // namespace

ClosedLoopResult simulate(const models::ControlledSystem& plant, FeedbackLaw& law,
                          const Eigen::Ref<const Eigen::VectorXd>& x0,
                          const SimulationOptions& options) {
  validate(plant, law, x0, options);
  if (options.sampling_period > 0.0 && options.sampling_period > options.duration)
    throw InvalidArgument("SimulationOptions.sampling_period: expected <= duration");
  law.reset();
  Loop loop(plant, law);
  ClosedLoopResult result;
  if (options.sampling_period > 0.0) {
    run_sampled(plant, loop, x0, options, result);
  } else {
    run_continuous(plant, loop, x0, options, result);
  }
  if (result.status == Status::success) result.message = "simulated to the end time";
  result.trajectory = std::move(loop.trajectory());
  return result;
}

}  // namespace mintime::control
