#pragma once

#include <Eigen/Core>
#include <array>

namespace mintime {

/// Cubic Hermite interpolation on [t0, t1] from values and first derivatives at both ends.
struct HermiteSegment {
  double t0;  ///< segment start [s]
  double t1;  ///< segment end [s]

  double length() const { return t1 - t0; }

  /// Basis weights (h00, h10, h01, h11) at t: p(t) = h00 p0 + h10 dp0 + h01 p1 + h11 dp1.
  std::array<double, 4> weights(double t) const {
    const double h = length();
    const double s = (t - t0) / h;
    const double s2 = s * s, s3 = s2 * s;
    return {2 * s3 - 3 * s2 + 1, (s3 - 2 * s2 + s) * h, -2 * s3 + 3 * s2, (s3 - s2) * h};
  }
  /// Weights of the time derivative.
  std::array<double, 4> derivative_weights(double t) const {
    const double h = length();
    const double s = (t - t0) / h;
    const double s2 = s * s;
    return {(6 * s2 - 6 * s) / h, 3 * s2 - 4 * s + 1, (-6 * s2 + 6 * s) / h, 3 * s2 - 2 * s};
  }

  template <class A, class B, class C, class D>
  auto value(double t, const A& p0, const B& dp0, const C& p1, const D& dp1) const {
    const auto w = weights(t);
    return (w[0] * p0 + w[1] * dp0 + w[2] * p1 + w[3] * dp1).eval();
  }
  template <class A, class B, class C, class D>
  auto derivative(double t, const A& p0, const B& dp0, const C& p1, const D& dp1) const {
    const auto w = derivative_weights(t);
    return (w[0] * p0 + w[1] * dp0 + w[2] * p1 + w[3] * dp1).eval();
  }

  /// Scalar versions.
  double value(double t, double p0, double dp0, double p1, double dp1) const {
    const auto w = weights(t);
    return w[0] * p0 + w[1] * dp0 + w[2] * p1 + w[3] * dp1;
  }
  double derivative(double t, double p0, double dp0, double p1, double dp1) const {
    const auto w = derivative_weights(t);
    return w[0] * p0 + w[1] * dp0 + w[2] * p1 + w[3] * dp1;
  }
};

}  // namespace mintime
