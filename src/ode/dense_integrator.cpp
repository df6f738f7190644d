#include "mintime/ode/dense_integrator.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <vector>

#include "mintime/core/error.hpp"

namespace mintime::ode {
namespace odeint = boost::numeric::odeint;
namespace {

using State = std::vector<double>;
using Stepper = odeint::result_of::make_dense_output<odeint::runge_kutta_dopri5<State>>::type;

bool crossed(Crossing crossing, double before, double after) {
  if (before == 0.0) return false;  // a run that starts on an event does not fire it again
  switch (crossing) {
    case Crossing::rising:
      return before < 0.0 && after >= 0.0;
    case Crossing::falling:
      return before > 0.0 && after <= 0.0;
    case Crossing::any:
      return (before < 0.0) != (after < 0.0) || after == 0.0;
  }
  return false;
}

}  // namespace

struct DenseIntegrator::Impl {
  RightHandSide rhs;
  int dim;
  IntegratorOptions options;
  Stepper stepper;
  double t = 0.0;  // logical time; the stepper may already have stepped past it
  State x;         // logical state
  State scratch;
  bool initialized = false;

  Impl(RightHandSide f, int n, const IntegratorOptions& o)
      : rhs(std::move(f)),
        dim(n),
        options(o),
        stepper(odeint::make_dense_output(
            o.absolute_tolerance, o.relative_tolerance,
            std::isfinite(o.max_step) ? o.max_step : 0.0,  // odeint: 0 means no cap
            odeint::runge_kutta_dopri5<State>())),
        x(n),
        scratch(n) {}

  void system(const State& state, State& dxdt, double time) const {
    Eigen::Map<const Eigen::VectorXd> xs(state.data(), dim);
    Eigen::Map<Eigen::VectorXd> dx(dxdt.data(), dim);
    rhs(time, xs, dx);
  }

  void state_at(double time, State& out) {
    if (time == stepper.current_time()) {
      out = stepper.current_state();
    } else {
      stepper.calc_state(time, out);
    }
  }

  double event_value(const Event& event, double time) {
    state_at(time, scratch);
    return event.function(time, Eigen::Map<const Eigen::VectorXd>(scratch.data(), dim));
  }
};

DenseIntegrator::DenseIntegrator(RightHandSide rhs, int dim, IntegratorOptions options) {
  if (!rhs) throw InvalidArgument("DenseIntegrator: right-hand side is empty");
  if (dim <= 0) throw InvalidArgument("DenseIntegrator: dim must be > 0");
  validate(options);
  impl_ = std::make_unique<Impl>(std::move(rhs), dim, options);
}

DenseIntegrator::~DenseIntegrator() = default;
DenseIntegrator::DenseIntegrator(DenseIntegrator&&) noexcept = default;
DenseIntegrator& DenseIntegrator::operator=(DenseIntegrator&&) noexcept = default;

int DenseIntegrator::dim() const {
  return impl_->dim;
}
double DenseIntegrator::time() const {
  return impl_->t;
}
Eigen::Map<const Eigen::VectorXd> DenseIntegrator::state() const {
  return {impl_->x.data(), impl_->dim};
}

void DenseIntegrator::initialize(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  check::finite("DenseIntegrator::initialize t", t);
  check::size("DenseIntegrator::initialize x", impl_->dim, x.size());
  for (int i = 0; i < x.size(); ++i) check::finite("DenseIntegrator::initialize x", x[i]);
  Eigen::Map<Eigen::VectorXd>(impl_->x.data(), impl_->dim) = x;
  impl_->t = t;
  impl_->stepper.initialize(impl_->x, t, impl_->options.initial_step);
  impl_->initialized = true;
}

RunResult DenseIntegrator::run(double t_end, std::span<const Event> events,
                               const StepObserver& observer) {
  Impl& m = *impl_;
  if (!m.initialized) throw InvalidArgument("DenseIntegrator::run: call initialize() first");
  check::finite("DenseIntegrator::run t_end", t_end);
  if (t_end < m.t) throw InvalidArgument("DenseIntegrator::run: t_end precedes the current time");
  for (const Event& e : events)
    if (!e.function) throw InvalidArgument("DenseIntegrator::run: an event function is empty");

  RunResult result;
  std::vector<double> before(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) before[i] = m.event_value(events[i], m.t);
  const auto system = [&m](const State& x, State& dxdt, double t) { m.system(x, dxdt, t); };

  while (m.t < t_end) {
    if (m.stepper.current_time() <= m.t) {
      if (result.steps >= m.options.max_steps) {
        result.status = Status::max_steps;
        break;
      }
      m.stepper.do_step(system);
      ++result.steps;
      const State& now = m.stepper.current_state();
      for (double v : now) {
        if (!std::isfinite(v)) {
          result.status = Status::numerical_failure;
          result.time = m.t;
          return result;
        }
      }
      if (!(m.stepper.current_time() > m.t)) {
        result.status = Status::step_size_underflow;
        break;
      }
    }
    const double segment_start = m.t;
    const double segment_end = std::min(m.stepper.current_time(), t_end);

    // Earliest event inside (segment_start, segment_end].
    int fired = -1;
    double fired_time = segment_end;
    for (std::size_t i = 0; i < events.size(); ++i) {
      const double after = m.event_value(events[i], segment_end);
      if (!crossed(events[i].crossing, before[i], after)) continue;
      const Event& event = events[i];
      auto g = [&](double time) { return m.event_value(event, time); };
      const double tol = m.options.event_tolerance;
      auto close_enough = [tol](double a, double b) {
        return std::abs(b - a) <= tol * (1.0 + std::abs(a));
      };
      std::uintmax_t iterations = 200;
      const double a = segment_start, b = segment_end;
      const double ga = before[i], gb = after;
      double hit = b;
      if (gb != 0.0) {
        auto bracket = boost::math::tools::toms748_solve(g, a, b, ga, gb, close_enough, iterations);
        hit = bracket.second;  // the side where the sign has changed
      }
      if (hit < fired_time || fired < 0) {
        fired = static_cast<int>(i);
        fired_time = hit;
      }
    }
    m.state_at(fired_time, m.x);
    m.t = fired_time;
    for (std::size_t i = 0; i < events.size(); ++i) before[i] = m.event_value(events[i], m.t);
    if (observer) observer(m.t, Eigen::Map<const Eigen::VectorXd>(m.x.data(), m.dim));
    if (fired >= 0) {
      result.event = fired;
      break;
    }
  }
  result.time = m.t;
  return result;
}

}  // namespace mintime::ode
