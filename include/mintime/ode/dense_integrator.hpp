#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <span>

#include "mintime/core/status.hpp"
#include "mintime/ode/integrator_options.hpp"

namespace mintime::ode {

/// dx/dt = f(t, x), written into `dxdt` (already sized).
using RightHandSide = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                         Eigen::Ref<Eigen::VectorXd> dxdt)>;
/// A scalar function of (t, x) whose zero crossing is an event.
using EventFunction = std::function<double(double t, const Eigen::Ref<const Eigen::VectorXd>& x)>;
/// Called with every accepted step's end point, and with the final point of a run.
using StepObserver = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x)>;

enum class Crossing { any, rising, falling };

struct Event {
  EventFunction function;
  Crossing crossing = Crossing::any;
};

struct RunResult {
  Status status = Status::success;
  double time = 0.0;  ///< where the run stopped [s]
  int event = -1;     ///< index of the event that stopped the run, -1 if none
  long steps = 0;     ///< accepted steps in this run
};

/// Adaptive Dormand-Prince 5(4) integration (Boost.Odeint) with its fourth-order dense output,
/// used to locate events to the event tolerance by a bracketing root finder (TOMS 748).
///
/// Boost.Odeint is used because it is a well-kept, allocation-free-per-step implementation with
/// dense output; what it lacks, event location, is added here on top of its interpolant.
class DenseIntegrator {
 public:
  DenseIntegrator(RightHandSide rhs, int dim, IntegratorOptions options = {});
  ~DenseIntegrator();
  DenseIntegrator(DenseIntegrator&&) noexcept;
  DenseIntegrator& operator=(DenseIntegrator&&) noexcept;

  int dim() const;
  /// (Re)starts at (t, x); call again after any discontinuity of f.
  void initialize(double t, const Eigen::Ref<const Eigen::VectorXd>& x);

  /// Integrates to t_end, or to the first zero crossing of one of `events`, whichever comes first.
  /// The observer sees every accepted step end before the stop and the stop point itself.
  RunResult run(double t_end, std::span<const Event> events = {},
                const StepObserver& observer = {});

  double time() const;
  Eigen::Map<const Eigen::VectorXd> state() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mintime::ode
