#pragma once

#include <array>
#include <complex>

#include "mintime/control/saturated_pd.hpp"
#include "mintime/models/flexible_arm.hpp"

namespace mintime::control {

/// PD gains that put the slowest closed-loop pole of the unsaturated loop u = -kp y1 - kv y2 as
/// far left as possible (paper 003, eqs 17-18, after Park and Asada).
struct OptimalPolePd {
  double kp;  ///< proportional gain [N m / rad]
  double kv;  ///< derivative gain [N m s / rad]
  PdGains gains() const { return {kv, kp / kv}; }
  std::array<std::complex<double>, 4> poles;  ///< closed-loop poles [1/s], sorted by real part
  bool closed_form;  ///< true: eqs 17-18 (b1^2/b0^2 <= 4); false: triple-root solution
};

/// For b1^2 <= 4 b0^2, eqs 17-18 (two double complex pairs at one real part). Otherwise the slowest
/// real part is maximised when three poles coincide at -p and the fourth is further left at -q: the
/// characteristic polynomial s^4 + kv S s^3 + (w^2 + kp S) s^2 + kv b0^2 w^2 s + kp b0^2 w^2
/// (S = b0^2 + b1^2) equals (s + p)^3 (s + q); that leaves one equation in p, solved by bracketing
/// (docs/derivations/optimal_pole_pd.md).
OptimalPolePd optimal_pole_pd(const models::FlexibleArm& arm);

/// Roots of the closed-loop characteristic polynomial for given kp, kv, sorted by real part.
std::array<std::complex<double>, 4> closed_loop_poles(const models::FlexibleArm& arm, double kp,
                                                      double kv);

}  // namespace mintime::control
