#pragma once

// BVPs with known solutions shared by the solver tests and benchmarks.

#include <cmath>

#include "mintime/bvp/bvp_problem.hpp"

namespace mintime::testing {

/// Bratu's problem y'' + lambda exp(y) = 0, y(0) = y(1) = 0, as a first-order system; it has no
/// solution for lambda above 3.5138.
inline bvp::BvpProblem bratu_problem(double lambda = 1.0) {
  using Vec = Eigen::VectorXd;
  using Mat = Eigen::MatrixXd;
  using bvp::ConstVectorRef;
  bvp::BvpProblem P;
  P.state_dim = 2;
  P.rhs = [lambda](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Vec> f) {
    f << y[1], -lambda * std::exp(y[0]);
  };
  P.rhs_jacobian = [lambda](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Mat> J,
                            Eigen::Ref<Mat>) { J << 0, 1, -lambda * std::exp(y[0]), 0; };
  P.boundary = [](ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef, Eigen::Ref<Vec> r) {
    r << ya[0], yb[0];
  };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> A,
                           Eigen::Ref<Mat> B, Eigen::Ref<Mat>) {
    A << 1, 0, 0, 0;
    B << 0, 0, 1, 0;
  };
  return P;
}

}  // namespace mintime::testing
