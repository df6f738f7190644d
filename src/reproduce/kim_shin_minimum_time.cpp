#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/reproduce/kim_shin.hpp"

namespace mintime::reproduce {

PumaMinimumTime puma_minimum_time(const Eigen::VectorXd& q0, const Eigen::VectorXd& qf,
                                  double payload, double eps_end) {
  const models::SerialChain chain = models::puma600_three_joints(payload);
  ocp::DynamicsAdapter<models::ArmDerivatives> dynamics(
      models::ArmDerivatives(models::ArmDynamics(chain, {}, models::ArmStateForm::torque)));
  const Eigen::Vector3d bound(300.0, 400.0, 200.0);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(6), xf = Eigen::VectorXd::Zero(6);
  x0.head(3) = q0;
  xf.head(3) = qf;
  // Weights 1 / U_j^2 make the energy term dimensionless, so one eps suits all three joints.
  const ocp::TimeEnergyProblem problem{x0, xf, -bound, bound, bound.cwiseAbs2().cwiseInverse()};
  indirect::ContinuationOptions options;
  options.eps_start = 1.0;
  options.eps_end = eps_end;
  options.final_time_guess = 0.5;
  options.max_steps = 80;
  options.collocation.tolerance = 1e-6;  // |H| stays well inside the checks' 1e-6
  const indirect::IndirectSolution s = indirect::solve_time_energy(dynamics, problem, options);
  PumaMinimumTime out;
  out.status = s.status;
  out.message = s.message;
  out.final_time = s.final_time;
  out.eps = s.eps;
  out.nodes = static_cast<int>(s.bvp.mesh.size());
  if (s.bvp.mesh.empty()) return out;
  const indirect::SolutionChecks checks = indirect::check_solution(dynamics, problem, s);
  out.final_state_error = checks.final_state_error;
  out.max_abs_hamiltonian = checks.max_abs_hamiltonian;
  out.saturated_share = indirect::saturated_time_share(problem, s);
  return out;
}

}  // namespace mintime::reproduce
