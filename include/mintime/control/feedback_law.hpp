#pragma once

#include <Eigen/Core>
#include <limits>

namespace mintime::control {

/// A feedback (or open-loop) law u = k(t, y) from the measured output y.
///
/// Laws with discrete modes (double-line PD, bang-bang then PD) expose a mode-switching function:
/// when it reaches zero from above the simulator calls advance_mode(). In continuous time the
/// instant is located by event detection; in sampled-data simulation it is checked at each sample.
/// control() must not allocate: it runs inside integrator steps.
class FeedbackLaw {
 public:
  virtual ~FeedbackLaw() = default;
  virtual int input_dim() const { return 1; }
  /// Outputs the law reads (y1, y2, ...): the plant must provide at least these.
  virtual int required_outputs() const { return 0; }
  /// Back to the first mode, before a new simulation.
  virtual void reset() {}
  virtual void control(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                       Eigen::Ref<Eigen::VectorXd> u) const = 0;
  /// > 0 while the current mode lasts; +infinity for laws with a single mode.
  virtual double mode_switch(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/) const {
    return std::numeric_limits<double>::infinity();
  }
  virtual void advance_mode() {}
};

}  // namespace mintime::control
