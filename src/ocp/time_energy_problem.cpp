#include "mintime/ocp/time_energy_problem.hpp"

#include <algorithm>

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

void minimise_hamiltonian(const Eigen::VectorXd& sigma, double eps, const Eigen::VectorXd& W,
                          const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                          ControlLaw& law) {
  const Eigen::Index nu = sigma.size();
  law.u.resize(nu);
  law.du_dsigma.setZero(nu);
  for (Eigen::Index j = 0; j < nu; ++j) {
    if (eps > 0.0) {
      const double free = unclamped_minimiser(sigma[j], eps, W[j]);
      law.u[j] = std::clamp(free, lower[j], upper[j]);
      if (free > lower[j] && free < upper[j]) law.du_dsigma[j] = -1.0 / (eps * W[j]);
    } else {  // bang-bang; sigma = 0 (singular) takes the midpoint
      law.u[j] = sigma[j] > 0.0   ? lower[j]
                 : sigma[j] < 0.0 ? upper[j]
                                  : 0.5 * (lower[j] + upper[j]);
    }
  }
}

ControlLaw minimise_hamiltonian(const Eigen::VectorXd& sigma, double eps, const Eigen::VectorXd& W,
                                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  ControlLaw law;
  minimise_hamiltonian(sigma, eps, W, lower, upper, law);
  return law;
}

double hamiltonian(double eps, const Eigen::VectorXd& W, const Eigen::VectorXd& u,
                   const Eigen::VectorXd& lam, const Eigen::VectorXd& f) {
  return 1.0 + 0.5 * eps * u.dot(W.cwiseProduct(u)) + lam.dot(f);
}

}  // namespace mintime::ocp
