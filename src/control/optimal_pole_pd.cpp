#include "mintime/control/optimal_pole_pd.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>

#include "mintime/core/error.hpp"

namespace mintime::control {

std::array<std::complex<double>, 4> closed_loop_poles(const models::FlexibleArm& arm, double kp,
                                                      double kv) {
  arm.validate();
  check::finite("closed_loop_poles kp", kp);
  check::finite("closed_loop_poles kv", kv);
  const double b0s = arm.b0 * arm.b0, S = b0s + arm.b1 * arm.b1, w2 = arm.omega * arm.omega;
  const std::array<double, 4> a{kp * b0s * w2, kv * b0s * w2, w2 + kp * S, kv * S};  // a0..a3
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  for (int i = 1; i < 4; ++i) companion(i, i - 1) = 1.0;
  for (int i = 0; i < 4; ++i) companion(i, 3) = -a[i];
  const Eigen::Vector4cd roots = companion.eigenvalues();
  std::array<std::complex<double>, 4> poles{roots[0], roots[1], roots[2], roots[3]};
  std::sort(poles.begin(), poles.end(), [](auto l, auto r) {
    return l.real() != r.real() ? l.real() < r.real() : l.imag() < r.imag();
  });
  return poles;
}

OptimalPolePd optimal_pole_pd(const models::FlexibleArm& arm) {
  arm.validate();
  const double b0s = arm.b0 * arm.b0, b1s = arm.b1 * arm.b1, S = b0s + b1s;
  const double w = arm.omega, w2 = w * w;
  OptimalPolePd r{};
  if (b1s <= 4.0 * b0s) {
    r.kp = w2 * b0s / (S * S);                   // eq 17
    r.kv = 2.0 * w * arm.b1 / std::pow(S, 1.5);  // eq 18
    r.closed_form = true;
  } else {
    // Matching s^3 and s^1 gives q(p); matching s^2 leaves F(p) = 0 on (sqrt(c/3), sqrt(c)),
    // where q runs from +infinity down to p (c = b0^2 w^2 / S).
    const double c = b0s * w2 / S;
    const auto q_of = [c](double p) { return p * (3.0 * c - p * p) / (3.0 * p * p - c); };
    const auto F = [&](double p) {
      const double q = q_of(p);
      return 3.0 * p * p + 3.0 * p * q - w2 - p * p * p * q / c;
    };
    const double lo = std::sqrt(c / 3.0), hi = std::sqrt(c);
    // F -> +inf at lo and F(hi) = 5c - w^2 < 0 when b1^2 > 4 b0^2; keep the largest root p.
    // Cells geometric in p - lo: the root approaches lo as P/Z grows (sqrt(c) = 2 pi Z is fixed).
    constexpr int cells = 400;
    double best = -1.0;
    double b = hi, fb = F(hi);
    for (int i = cells - 1; i >= 0 && best < 0.0; --i) {
      const double a = lo + (hi - lo) * std::pow(1e-12, 1.0 - static_cast<double>(i) / cells),
                   fa = F(a);
      if ((fa < 0.0) != (fb < 0.0)) {
        std::uintmax_t iterations = 200;
        auto root = boost::math::tools::toms748_solve(
            F, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(52), iterations);
        best = 0.5 * (root.first + root.second);
      }
      b = a;
      fb = fa;
    }
    if (best < 0.0) throw std::logic_error("optimal_pole_pd: triple-root equation not bracketed");
    const double p = best, q = q_of(p);
    r.kv = (3.0 * p + q) / S;
    r.kp = p * p * p * q / (b0s * w2);
    r.closed_form = false;
  }
  r.poles = closed_loop_poles(arm, r.kp, r.kv);
  return r;
}

}  // namespace mintime::control
