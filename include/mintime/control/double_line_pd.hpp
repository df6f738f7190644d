#pragma once

#include "mintime/control/saturated_pd.hpp"
#include "mintime/ocp/flexible_time_optimal.hpp"

namespace mintime::control {

/// Paper 003, eqs 11-12: eq 11 (line A through s1 and s2, referenced to s2) while the arm is on
/// the start's side of y1_0 / 2, then eq 12 (line B through s3 and the origin).
class DoubleLinePd final : public FeedbackLaw {
 public:
  /// `midpoint` is s2; the switch happens when y1 passes y1_0 / 2 (y1 <= y1_0/2 for y1_0 > 0).
  DoubleLinePd(double k, double rho1, double rho2, ocp::PhasePoint midpoint, double y1_0,
               double bound);
  void reset() override { second_half_ = false; }
  int required_outputs() const override { return 2; }
  void control(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
               Eigen::Ref<Eigen::VectorXd> u) const override;
  double mode_switch(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const override;
  void advance_mode() override { second_half_ = true; }
  bool in_second_half() const { return second_half_; }

 private:
  SaturatedPd first_;
  SaturatedPd second_;
  double y1_0_;
  bool second_half_ = false;
};

}  // namespace mintime::control
