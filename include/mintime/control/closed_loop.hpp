#pragma once

#include <string>

#include "mintime/control/feedback_law.hpp"
#include "mintime/core/status.hpp"
#include "mintime/core/trajectory.hpp"
#include "mintime/models/controlled_system.hpp"
#include "mintime/ode/integrator_options.hpp"

namespace mintime::control {

struct SimulationOptions {
  double duration = 1.0;  ///< simulated time from t = 0 [s]
  /// Sampling period of a zero-order-hold controller [s]; 0 means continuous-time feedback.
  double sampling_period = 0.0;
  ode::IntegratorOptions integrator{};
  /// Largest number of mode switches (a chattering law would otherwise never finish).
  long max_mode_switches = 1000;
};

struct ClosedLoopResult {
  Status status = Status::success;
  std::string message;
  Trajectory trajectory;   ///< plant states, their rates and the applied control
  long steps = 0;          ///< accepted integrator steps
  long mode_switches = 0;  ///< times the law advanced its mode
};

/// Simulates the plant under the law from state x0 at t = 0.
///
/// Continuous time: the law is evaluated inside every integrator stage; mode switches are located
/// by event detection and the integrator restarts there. Sampled data: the output is sampled every
/// `sampling_period`, the law (and its mode switch test) is evaluated at the samples only, and the
/// input is held constant in between while the plant is integrated with the full tolerance. The law
/// may be designed for another model than the plant (model error). The law is reset first.
ClosedLoopResult simulate(const models::ControlledSystem& plant, FeedbackLaw& law,
                          const Eigen::Ref<const Eigen::VectorXd>& x0,
                          const SimulationOptions& options);

}  // namespace mintime::control
