#include "mintime/control/saturated_pd.hpp"

#include <algorithm>

#include "mintime/core/error.hpp"

namespace mintime::control {

void PdGains::validate() const {
  check::positive("PdGains.k", k);
  check::positive("PdGains.rho [1/s]", rho);
}

SaturatedPd::SaturatedPd(PdGains gains, double bound, double y1_ref, double y2_ref)
    : gains_(gains), bound_(bound), y1_ref_(y1_ref), y2_ref_(y2_ref) {
  gains_.validate();
  check::positive("SaturatedPd bound (M)", bound);
  check::finite("SaturatedPd y1_ref", y1_ref);
  check::finite("SaturatedPd y2_ref", y2_ref);
}

double SaturatedPd::value(double y1, double y2) const {
  const double u = -gains_.k * (gains_.rho * (y1 - y1_ref_) + (y2 - y2_ref_));
  return std::clamp(u, -bound_, bound_);
}

void SaturatedPd::control(double, const Eigen::Ref<const Eigen::VectorXd>& y,
                          Eigen::Ref<Eigen::VectorXd> u) const {
  u[0] = value(y[0], y[1]);
}

}  // namespace mintime::control
