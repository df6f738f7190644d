#include "mintime/indirect/path_energy.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "mintime/core/error.hpp"

namespace mintime::indirect {

std::optional<double> path_energy(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem, const StatePath& path,
                                  double T, int intervals) {
  const int nx = dynamics.state_dim(), nu = dynamics.control_dim();
  problem.validate(nx, nu);
  if (!path) throw InvalidArgument("path_energy: expected a path");
  check::positive("path_energy T [s]", T);
  if (intervals < 2 || intervals % 2 != 0)
    throw InvalidArgument("path_energy intervals: expected an even number >= 2");
  const Eigen::VectorXd W = problem.weight_vector(nu);
  const auto meets = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& target, bool start) {
    for (int i = 0; i < nx; ++i) {
      const bool free = start ? problem.initial_is_free(i) : problem.final_is_free(i);
      if (!free && !(std::abs(x[i] - target[i]) <= 1e-9 * (1.0 + std::abs(target[i]))))
        return false;
    }
    return true;
  };
  Eigen::VectorXd x, rate, a, u;
  Eigen::MatrixXd fx, fu;
  // The rates against the states: Simpson's rule over each pair of intervals and over [0, T].
  const double h = T / intervals;
  Eigen::VectorXd x_pair, x_start, rate_before, rate_pair, integral = Eigen::VectorXd::Zero(nx);
  const auto consistent = [](const Eigen::VectorXd& change, const Eigen::VectorXd& integrated,
                             const Eigen::VectorXd& at) {
    return ((change - integrated).array().abs() <= 1e-6 * (1.0 + at.array().abs())).all();
  };
  double sum = 0.0;
  for (int k = 0; k <= intervals; ++k) {
    const double s = static_cast<double>(k) / intervals;
    path(s, T, x, rate);
    if (x.size() != nx || rate.size() != nx || !x.allFinite() || !rate.allFinite())
      return std::nullopt;
    if (k == 0) {
      x_start = x_pair = x;
      rate_pair = rate;
    } else if (k % 2 == 1) {
      rate_before = rate;
    } else {
      const Eigen::VectorXd piece = h / 3.0 * (rate_pair + 4.0 * rate_before + rate);
      if (!consistent(x - x_pair, piece, x)) return std::nullopt;
      integral += piece;
      x_pair = x;
      rate_pair = rate;
    }
    if (k == intervals && !consistent(x - x_start, integral, x)) return std::nullopt;
    if ((k == 0 && !meets(x, problem.initial_state, true)) ||
        (k == intervals && !meets(x, problem.final_state, false)))
      return std::nullopt;
    dynamics.jacobians(x, Eigen::VectorXd::Zero(nu), a, fx, fu);
    u = fu.colPivHouseholderQr().solve(rate - a);
    const double residual = (a + fu * u - rate).norm();
    if (!u.allFinite() || !(residual <= 1e-6 * (1.0 + rate.norm()))) return std::nullopt;
    if ((u.array() < problem.control_lower.array()).any() ||
        (u.array() > problem.control_upper.array()).any())
      return std::nullopt;
    const double weight = k == 0 || k == intervals ? 1.0 : k % 2 == 1 ? 4.0 : 2.0;
    sum += weight * 0.5 * u.dot(W.cwiseProduct(u));
  }
  return sum * T / (3.0 * intervals);
}

bool dearer_than_path(double J, double reference, double tolerance) {
  const double margin = std::max(1e-3, 100.0 * tolerance);
  return J > (1.0 + margin) * reference;
}

}  // namespace mintime::indirect
