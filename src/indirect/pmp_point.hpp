#pragma once

// One point of Pontryagin's conditions for a TimeEnergyProblem: u* = argmin H, f, fx' lam and,
// for the collocation Jacobian, fx and the Hessian of lam' f. Shared by the PMP boundary value
// problem and the solvers that read controls and H off its solutions.

#include <Eigen/Core>
#include <algorithm>

#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::indirect::detail {

/// Evaluates the PMP right-hand side and its Jacobian at one point.
class PmpPoint {
 public:
  PmpPoint(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem, double eps)
      : dyn(dynamics),
        nx(dynamics.state_dim()),
        nu(dynamics.control_dim()),
        cost(problem, nu, eps) {}

  /// x and lam <- the halves of y = (x, lam). A plain copy: Eigen's run-time-sized segment
  /// assignment costs more in set-up than the few values it moves, at every node and midpoint.
  void split(const Eigen::Ref<const Eigen::VectorXd>& y) {
    x.resize(nx);
    lam.resize(nx);
    std::copy(y.data(), y.data() + nx, x.data());
    std::copy(y.data() + nx, y.data() + 2 * nx, lam.data());
  }

  /// fu and sigma = fu' lam at (x, lam).
  void switching_at(const Eigen::VectorXd& x, const Eigen::VectorXd& lam) {
    dyn.input_matrix(x, fu);
    // Column by column: Eigen's run-time-sized gemv costs more in dispatch than in arithmetic
    // for a few controls.
    sigma.resize(nu);
    for (int j = 0; j < nu; ++j) sigma[j] = fu.col(j).dot(lam);
  }

  /// u*, f, fu and adjoint = fx' lam at (x, lam); with second_order also fx and the Hessian of
  /// lam' f over (x, u).
  void evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& lam, bool second_order = false) {
    // The system is control-affine: fu does not depend on u, so u* comes first.
    switching_at(x, lam);
    ocp::minimise_hamiltonian(sigma, cost, law);
    if (second_order) {
      dyn.second_order(x, law.u, lam, f, fx, fu, gradient, H);
      adjoint = gradient.head(nx);
    } else {
      dyn.value_and_adjoint(x, law.u, lam, f, adjoint);
    }
  }

  ocp::DifferentiableDynamics& dyn;
  int nx, nu;
  ocp::RunningCost cost;  ///< with the eps of this point
  Eigen::VectorXd f, sigma, adjoint;
  Eigen::MatrixXd fx, fu;
  ocp::ControlLaw law;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd H;  ///< Hessian of lam' f over (x, u)
  // Buffers of the BVP callbacks, reused from point to point.
  Eigen::VectorXd x, lam;
};

}  // namespace mintime::indirect::detail
