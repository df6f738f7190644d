#pragma once

// What the time-energy continuation and the routes that start it share: option checks, the
// acceptance of a free-time step, its log entry, the solution read off a BVP, and the scaling of a
// fixed-time solution into an exact free-time one (docs/derivations/pmp_time_energy.md).

#include <functional>
#include <string>
#include <vector>

#include "mintime/bvp/collocation_solver.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"
#include "mintime/ode/dense_integrator.hpp"

namespace mintime::indirect::detail {

/// Steps a motion_under run may take: such motions only seed guesses, and one that needs more (an
/// arm falling from an unstable rest and tumbling for 1e4 s took 4 minutes) seeds nothing useful.
inline constexpr long kMotionSteps = 100'000;

/// The motion x' = f(x, u) from x0 under the constant control u, initialised at t = 0; a run
/// stops with Status::max_steps after kMotionSteps steps.
ode::DenseIntegrator motion_under(ocp::DifferentiableDynamics& dynamics, const Eigen::VectorXd& u,
                                  const Eigen::VectorXd& x0);

/// Continues the free-time solution `from` (at from.eps) through the problems at(s) for s from 0
/// (from's own) to 1 in HomotopySteps, each BVP from the secant guess, before s = 1 at
/// options.intermediate_tolerance; each step logged after its `label` and s. `out` starts as `from`
/// and ends as the last accepted solution, its log from's log and the steps; returns the s reached
/// (1: `out` solves at(1)).
double continue_in_cost(ocp::DifferentiableDynamics& dynamics,
                        const std::function<ocp::TimeEnergyProblem(double)>& at,
                        const IndirectSolution& from, const ContinuationOptions& options,
                        const std::string& label, IndirectSolution& out);

/// "[w1, w2, ...]" to three significant digits, for messages.
std::string weights_text(const Eigen::VectorXd& w);

/// The problem and final_time of a minimum-energy solve by `who` (a function's name): valid, T > 0
/// and no fuel term, which int u'Wu / 2 does not have.
void validate_minimum_energy(ocp::DifferentiableDynamics& dynamics,
                             const ocp::TimeEnergyProblem& problem, double final_time,
                             const std::string& who);

/// The options a fixed-time start and its steps use (solve_minimum_energy's too).
void validate_step_options(const ContinuationOptions& options);

/// Those and the continuation's own: eps range, step factors, T guess and search.
void validate_continuation(const ContinuationOptions& options);

/// Physical time, states, costates, controls and switching functions of out.bvp at out.eps.
void fill_from_bvp(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
                   IndirectSolution& out);

/// The collocation options of a step: the final one at options.collocation's tolerance, those
/// before it at the intermediate tolerance.
bvp::CollocationOptions collocation_at(const ContinuationOptions& options, bool last);

/// A free-time PMP solution: converged, with T > 0.
bool accepted(const bvp::BvpSolution& s);

/// The status of a BVP that was not accepted (T <= 0 counts as not converged).
Status failure_status(const bvp::BvpSolution& s);

/// The log entry of a free-time BVP at eps.
ContinuationStep step_of(double eps, const bvp::BvpSolution& s);

/// True (and `out` the answer T = 0) when the target equals the start.
bool trivial_transfer(const ocp::TimeEnergyProblem& problem, IndirectSolution& out);

/// H at the last node of a PMP solution y (2 nx rows) at eps; constant along a fixed-time one.
double end_hamiltonian(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
                       double eps, const Eigen::MatrixXd& y);

/// A fixed-time solution as the start of the free-time problem: at eps with T = the fixed time.
struct FreeTimeStart {
  double eps = 0.0, T = 0.0;
  std::vector<double> mesh;
  Eigen::MatrixXd y;
  bool scaled = false;  ///< an exact free-time solution; else a fixed-time one (H = H0 != 0)
};

/// The fixed-time solution s (T, solved at eps) scaled into an exact free-time solution.
/// H is constant along it, H = c + h0 (c the time weight). Scaling eps and the costates by one
/// factor k leaves u = clamp(-sigma / eps) and the costate equations unchanged and turns H into
/// c + k h0: with k = -c / h0 (h0 < 0) the same trajectory is an exact free-time solution at
/// k eps, T = the fixed time (k < 1 when that T is shorter than the optimum at eps). The
/// continuation starts there instead of asking Newton to grow the costates by
/// orders of magnitude. eps = 0 where h0 >= 0 or k is beyond 1e6: too long a T to scale.
FreeTimeStart scaled_start(ocp::DifferentiableDynamics& dynamics,
                           const ocp::TimeEnergyProblem& problem, double eps, double T,
                           const bvp::BvpSolution& s);

/// The growth factor of a continuation step's node budget: options.step_mesh_growth for a step
/// to a tighter tolerance than its start was solved at, its square root for a step at the same
/// (or a looser) tolerance, from a solution at that tolerance: steps of that kind that converge
/// grow their meshes by at most 2.6 times (134 moving-target and 80 eps steps on 28 problems),
/// and a failing one would otherwise refine up to 16 times its mesh before it is shortened.
double node_budget_growth(const ContinuationOptions& options, bool same_tolerance);

/// Caps collocation.max_nodes at a continuation step's node budget for a start on mesh_size
/// nodes (node_budget_growth(options, same_tolerance) times it plus step_mesh_slack): a step whose
/// mesh outgrows that is failing, and refinement would spend the whole node cap on it. True when
/// it capped.
bool cap_step_mesh(const ContinuationOptions& options, std::size_t mesh_size,
                   bvp::CollocationOptions& collocation, bool same_tolerance);

}  // namespace mintime::indirect::detail
