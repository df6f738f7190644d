#include "mintime/ode/integrator_options.hpp"

#include "mintime/core/error.hpp"

namespace mintime::ode {

void validate(const IntegratorOptions& options) {
  check::positive("IntegratorOptions.absolute_tolerance", options.absolute_tolerance);
  check::positive("IntegratorOptions.relative_tolerance", options.relative_tolerance);
  check::positive("IntegratorOptions.initial_step", options.initial_step);
  if (!(options.max_step > 0.0))
    throw InvalidArgument("IntegratorOptions.max_step: expected > 0 (or infinity)");
  if (options.max_steps <= 0) throw InvalidArgument("IntegratorOptions.max_steps: expected > 0");
  check::positive("IntegratorOptions.event_tolerance", options.event_tolerance);
}

}  // namespace mintime::ode
