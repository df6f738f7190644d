#include "mintime/control/double_line_pd.hpp"

#include <limits>

#include "mintime/core/error.hpp"

namespace mintime::control {

DoubleLinePd::DoubleLinePd(double k, double rho1, double rho2, ocp::PhasePoint midpoint,
                           double y1_0, double bound)
    : first_({k, rho1}, bound, midpoint.y1, midpoint.y2), second_({k, rho2}, bound), y1_0_(y1_0) {
  check::non_zero("DoubleLinePd y1_0", y1_0);
}

void DoubleLinePd::control(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                           Eigen::Ref<Eigen::VectorXd> u) const {
  (second_half_ ? second_ : first_).control(t, y, u);
}

double DoubleLinePd::mode_switch(double, const Eigen::Ref<const Eigen::VectorXd>& y) const {
  if (second_half_) return std::numeric_limits<double>::infinity();
  return (y1_0_ > 0 ? 1.0 : -1.0) * (y[0] - 0.5 * y1_0_);
}

}  // namespace mintime::control
