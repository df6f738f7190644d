#pragma once

// The Jacobian of the PMP right-hand side (T f, -T fx' lam) over y = (x, lam), assembled from the
// pieces a PmpPoint evaluates (fx, fu, the Hessian of lam' f, du*/dsigma).

#include <Eigen/Core>

namespace mintime::indirect::detail {

/// J (2 nx x 2 nx) at one point. With u = u*(sigma), sigma = fu' lam and du/dsigma = D diagonal:
///   d(T f)/dx = T (fx + fu D Hux),      d(T f)/dlam = T fu D fu',
///   d(-T fx' lam)/dx = -T (Hxx + Hxu D Hux),  d(-T fx' lam)/dlam = -T (fx' + Hxu D fu')
/// (H the Hessian of lam' f over (x, u), Hxu = Hux'). Controls with D_j = 0 (saturated) add
/// nothing and are skipped: at small eps most of them are saturated most of the time.
void pmp_jacobian(double T, const Eigen::MatrixXd& fx, const Eigen::MatrixXd& fu,
                  const Eigen::MatrixXd& H, const Eigen::VectorXd& D,
                  Eigen::Ref<Eigen::MatrixXd> J);

}  // namespace mintime::indirect::detail
