#pragma once

#include <limits>

namespace mintime::ode {

/// Settings of the adaptive Dormand-Prince 5(4) integrator.
struct IntegratorOptions {
  double absolute_tolerance = 1e-10;  ///< per-component absolute error bound [state units]
  double relative_tolerance = 1e-10;  ///< per-component relative error bound [-]
  double initial_step = 1e-6;         ///< first trial step [s]; adapted at once
  /// Largest step [s]; infinity leaves it to the error control. A finite cap keeps short events
  /// (a band left and re-entered within one step) from being stepped over.
  double max_step = std::numeric_limits<double>::infinity();
  long max_steps = 50'000'000;     ///< accepted steps before the run stops with Status::max_steps
  double event_tolerance = 1e-14;  ///< event time accuracy [s], relative to |t| + 1
};

/// Validates options; throws InvalidArgument naming the bad field.
void validate(const IntegratorOptions& options);

}  // namespace mintime::ode
