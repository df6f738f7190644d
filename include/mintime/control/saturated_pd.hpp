#pragma once

#include "mintime/control/feedback_law.hpp"

namespace mintime::control {

/// Gains of a PD law written as u = -k (rho e + de/dt): k_v = k, k_p = k rho.
struct PdGains {
  double k;    ///< derivative gain [input unit per (rad/s)]
  double rho;  ///< ratio of proportional to derivative gain [1/s]

  double kp() const { return k * rho; }
  double kv() const { return k; }
  /// Throws InvalidArgument unless both are finite and > 0.
  void validate() const;
};

/// Paper 003, eqs 2, 11, 12: u = clamp(-k (rho (y1 - y1_ref) + (y2 - y2_ref)), -M, M).
class SaturatedPd final : public FeedbackLaw {
 public:
  SaturatedPd(PdGains gains, double bound, double y1_ref = 0.0, double y2_ref = 0.0);
  int required_outputs() const override { return 2; }
  void control(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
               Eigen::Ref<Eigen::VectorXd> u) const override;
  double value(double y1, double y2) const;
  const PdGains& gains() const { return gains_; }
  double bound() const { return bound_; }

 private:
  PdGains gains_;
  double bound_;
  double y1_ref_;
  double y2_ref_;
};

}  // namespace mintime::control
