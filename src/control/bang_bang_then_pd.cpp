#include "mintime/control/bang_bang_then_pd.hpp"

#include <limits>

#include "mintime/core/error.hpp"

namespace mintime::control {

BangBangThenPd::BangBangThenPd(ocp::BangBangSchedule schedule)
    : schedule_(std::move(schedule)),
      handover_(std::numeric_limits<double>::infinity()),
      pd_({1.0, 1.0}, 1.0),
      has_pd_(false) {
  schedule_.validate();
}

BangBangThenPd::BangBangThenPd(ocp::BangBangSchedule schedule, double handover, SaturatedPd pd)
    : schedule_(std::move(schedule)), handover_(handover), pd_(pd), has_pd_(true) {
  schedule_.validate();
  check::non_negative("BangBangThenPd handover time [s]", handover);
}

void BangBangThenPd::reset() {
  interval_ = 0;
  feedback_ = has_pd_ && handover_ <= 0.0;
}

double BangBangThenPd::mode_end() const {
  if (feedback_) return std::numeric_limits<double>::infinity();
  const double next_switch = interval_ < schedule_.levels.size()
                                 ? schedule_.times[interval_ + 1]
                                 : std::numeric_limits<double>::infinity();
  return std::min(next_switch, has_pd_ ? handover_ : next_switch);
}

void BangBangThenPd::control(double, const Eigen::Ref<const Eigen::VectorXd>& y,
                             Eigen::Ref<Eigen::VectorXd> u) const {
  if (feedback_) {
    pd_.control(0.0, y, u);
  } else {
    u[0] = interval_ < schedule_.levels.size() ? schedule_.levels[interval_] : 0.0;
  }
}

double BangBangThenPd::mode_switch(double t, const Eigen::Ref<const Eigen::VectorXd>&) const {
  return mode_end() - t;
}

void BangBangThenPd::advance_mode() {
  if (feedback_) return;
  if (has_pd_ && mode_end() == handover_) {
    feedback_ = true;
  } else if (interval_ < schedule_.levels.size()) {
    ++interval_;
  }
}

}  // namespace mintime::control
