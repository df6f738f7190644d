#include "mintime/ocp/time_energy_problem.hpp"

#include <algorithm>
#include <cmath>

#include "mintime/core/error.hpp"

namespace mintime::ocp {

void TimeEnergyProblem::validate(int nx, int nu) const {
  check::size("TimeEnergyProblem.initial_state", nx, initial_state.size());
  check::size("TimeEnergyProblem.final_state", nx, final_state.size());
  check::size("TimeEnergyProblem.control_lower", nu, control_lower.size());
  check::size("TimeEnergyProblem.control_upper", nu, control_upper.size());
  if (!initial_state.allFinite() || !final_state.allFinite())
    throw InvalidArgument("TimeEnergyProblem: initial and final states must be finite");
  for (int j = 0; j < nu; ++j)
    check::ordered("TimeEnergyProblem control bounds (input " + std::to_string(j) + ")",
                   control_lower[j], control_upper[j]);
  if (weights.size() != 0) {
    check::size("TimeEnergyProblem.weights", nu, weights.size());
    for (int j = 0; j < nu; ++j) check::positive("TimeEnergyProblem.weights", weights[j]);
  }
  if (!(std::isfinite(time_weight) && time_weight > 0.0))
    throw InvalidArgument("TimeEnergyProblem.time_weight: expected a finite number > 0");
  if (fuel_weights.size() != 0) {
    check::size("TimeEnergyProblem.fuel_weights", nu, fuel_weights.size());
    for (int j = 0; j < nu; ++j)
      if (!(std::isfinite(fuel_weights[j]) && fuel_weights[j] >= 0.0))
        throw InvalidArgument("TimeEnergyProblem.fuel_weights: expected finite numbers >= 0");
  }
  if (!initial_free.empty())
    check::size("TimeEnergyProblem.initial_free", nx, static_cast<long>(initial_free.size()));
  if (!final_free.empty())
    check::size("TimeEnergyProblem.final_free", nx, static_cast<long>(final_free.size()));
}

bool TimeEnergyProblem::reached_at_start() const {
  for (Eigen::Index i = 0; i < initial_state.size(); ++i)
    if (!initial_is_free(static_cast<int>(i)) && !final_is_free(static_cast<int>(i)) &&
        initial_state[i] != final_state[i])
      return false;
  return true;
}

Eigen::VectorXd TimeEnergyProblem::weight_vector(int nu) const {
  return weights.size() ? weights : Eigen::VectorXd::Ones(nu);
}

Eigen::VectorXd TimeEnergyProblem::fuel_vector(int nu) const {
  return fuel_weights.size() ? fuel_weights : Eigen::VectorXd::Zero(nu);
}

RunningCost::RunningCost(const TimeEnergyProblem& problem, int nu, double eps)
    : eps(eps),
      time(problem.time_weight),
      W(problem.weight_vector(nu)),
      fuel(problem.fuel_vector(nu)),
      lower(problem.control_lower),
      upper(problem.control_upper) {}

double RunningCost::value(const Eigen::VectorXd& u) const {
  return time + fuel.dot(u.cwiseAbs()) + 0.5 * eps * u.dot(W.cwiseProduct(u));
}

void minimise_hamiltonian(const Eigen::VectorXd& sigma, const RunningCost& cost, ControlLaw& law) {
  const Eigen::Index nu = sigma.size();
  law.u.resize(nu);
  law.du_dsigma.setZero(nu);
  for (Eigen::Index j = 0; j < nu; ++j) {
    const double lo = cost.lower[j], hi = cost.upper[j], F = cost.fuel[j];
    if (cost.eps > 0.0) {
      const double free = cost.unclamped_minimiser(sigma[j], static_cast<int>(j));
      law.u[j] = std::clamp(free, lo, hi);
      if (free > lo && free < hi && (F == 0.0 || std::abs(sigma[j]) > F))
        law.du_dsigma[j] = -1.0 / (cost.eps * cost.W[j]);
    } else {
      // Bang-(off-)bang: F |u| + sigma u is linear on each side of 0, so the minimum is at a
      // bound or at 0. Where both bounds tie (sigma = 0 without fuel: a singular arc) it takes
      // their middle; a tie of a bound with 0 (|sigma| = F) keeps the bound.
      const auto g = [&](double u) { return F * std::abs(u) + sigma[j] * u; };
      double best = lo;
      for (const double u : {hi, std::clamp(0.0, lo, hi)})
        if (g(u) < g(best)) best = u;
      if (g(lo) == g(hi) && g(lo) <= g(std::clamp(0.0, lo, hi))) best = 0.5 * (lo + hi);
      law.u[j] = best;
    }
  }
}

ControlLaw minimise_hamiltonian(const Eigen::VectorXd& sigma, const RunningCost& cost) {
  ControlLaw law;
  minimise_hamiltonian(sigma, cost, law);
  return law;
}

}  // namespace mintime::ocp
