#pragma once

#include "mintime/control/saturated_pd.hpp"
#include "mintime/ocp/bang_bang_schedule.hpp"

namespace mintime::control {

/// Open-loop bang-bang schedule; with a handover time, a saturated PD law from then on (paper 003,
/// section 4: PD after 90 % of the theoretical travel time). Without a handover the schedule runs
/// to its end and the control is 0 afterwards.
class BangBangThenPd final : public FeedbackLaw {
 public:
  /// Pure open-loop bang-bang.
  explicit BangBangThenPd(ocp::BangBangSchedule schedule);
  /// Bang-bang until `handover` [s], then `pd`.
  BangBangThenPd(ocp::BangBangSchedule schedule, double handover, SaturatedPd pd);

  void reset() override;
  int required_outputs() const override { return (has_pd_ ? 2 : 0); }
  void control(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
               Eigen::Ref<Eigen::VectorXd> u) const override;
  /// Time to the next switch of the schedule or to the handover: the schedule's switches are
  /// modes too, so the integrator restarts at each discontinuity of u.
  double mode_switch(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const override;
  void advance_mode() override;

 private:
  /// End of the current mode [s]: the next switch of the schedule or the handover.
  double mode_end() const;

  ocp::BangBangSchedule schedule_;
  double handover_;
  SaturatedPd pd_;
  bool has_pd_;
  std::size_t interval_ = 0;  ///< current interval of the schedule; == levels.size() once over
  bool feedback_ = false;
};

}  // namespace mintime::control
