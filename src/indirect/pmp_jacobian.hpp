#pragma once

// The Jacobian of the PMP right-hand side (T f, -T fx' lam) over y = (x, lam), assembled from the
// pieces a PmpPoint evaluates (fx, fu, the Hessian of lam' f, du*/dsigma).

#include <Eigen/Core>

namespace mintime::indirect::detail {

/// J (2 nx x 2 nx) at one point. With u = u*(sigma), sigma = fu' lam and du/dsigma = D diagonal:
///   d(T f)/dx = T (fx + fu D Hux),      d(T f)/dlam = T fu D fu',
///   d(-T fx' lam)/dx = -T (Hxx + Hxu D Hux),  d(-T fx' lam)/dlam = -T (fx' + Hxu D fu')
/// (H the Hessian of lam' f over (x, u), Hxu = Hux'). Controls with D_j = 0 (saturated) add
/// nothing and are skipped: at small eps most of them are saturated most of the time. The
/// kernel for the state dimension is picked once, on construction.
class PmpJacobian {
 public:
  explicit PmpJacobian(int state_dim);
  void operator()(double T, const Eigen::MatrixXd& fx, const Eigen::MatrixXd& fu,
                  const Eigen::MatrixXd& H, const Eigen::VectorXd& D,
                  Eigen::Ref<Eigen::MatrixXd> J) const;

  using Kernel = void (*)(int, int, double, const double*, long, const double*, long, const double*,
                          long, const double*, double*, long);

 private:
  int nx_;
  Kernel kernel_;
};

}  // namespace mintime::indirect::detail
