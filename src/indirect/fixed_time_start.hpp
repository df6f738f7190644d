#pragma once

// The fixed-time PMP problems that start the time-energy continuation without hand-made costate
// guesses: from guessed paths, from a nearby solution, or by moving the target
// (docs/derivations/pmp_time_energy.md).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mintime/bvp/collocation_solver.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::indirect::detail {

/// Costates lam whose minimiser of H is the control u that best fits x' = a(x) + B(x) u to the
/// rate `rate` of a guessed path (least squares, clamped into the box): the min-norm solution of
/// sigma = B' lam = -eps W u. With zero costates the guess would mean u = 0, which under gravity
/// lets the arm fall and puts Newton's start far from any solution.
Eigen::VectorXd fitting_costates(ocp::DifferentiableDynamics& dynamics,
                                 const ocp::TimeEnergyProblem& problem, double eps,
                                 const Eigen::VectorXd& x, const Eigen::VectorXd& rate);

/// The guess path (options.guess_path when use_path, else the straight line from start to
/// target) over T, with costates that make u* the control fitting the path's rate best (zero for
/// drift-free rest states, the holding torque under gravity), on options.initial_nodes equally
/// spaced nodes.
void fixed_time_start_guess(ocp::DifferentiableDynamics& dynamics,
                            const ocp::TimeEnergyProblem& problem,
                            const ContinuationOptions& options, double eps, double T, bool use_path,
                            std::vector<double>& mesh, Eigen::MatrixXd& y);

/// Where a fixed-time solution came from.
enum class FixedTimeGuess {
  straight_line,    ///< the straight line from start to target
  guess_path,       ///< options.guess_path
  nearby_solution,  ///< the converged fixed-time solution at the nearest other T
  moving_target,    ///< the target moved from where the holding motion ends (moving_target_start)
  fine_mesh,        ///< either guess, on the mesh fine enough for the fastest mode of f_x
};

/// The log entry of a fixed-time BVP at (eps, T) with its message.
ContinuationStep fixed_time_step(double eps, double T, const bvp::BvpSolution& s,
                                 const std::string& message);

/// Converged fixed-time solutions at one eps, with their T (in the order found).
using FixedTimeSolutions = std::vector<std::pair<double, bvp::BvpSolution>>;

/// The fixed-time problem at (eps, T) from one guess (FixedTimeGuess::straight_line or
/// guess_path), logged in `log` with its message after `label` and reported to options.progress.
bvp::BvpSolution fixed_time_attempt(ocp::DifferentiableDynamics& dynamics,
                                    const ocp::TimeEnergyProblem& problem,
                                    const ContinuationOptions& options, double eps, double T,
                                    bool use_path, const bvp::CollocationOptions& collocation,
                                    const std::string& label, std::vector<ContinuationStep>& log);

/// The fixed-time problem at (eps, T) from the straight line, then from options.guess_path where
/// that fails (Newton's region of convergence from any one guess is a matter of luck), and where
/// both fail both again on an equally spaced mesh fine enough for the fastest mode of f_x along
/// the straight line (h |lambda| <= 4), if that is at least twice initial_nodes: on a mesh too
/// coarse for a fast mode Newton converges to a collocation solution far from the true one
/// (`fine_mesh` false: not tried). `source` says which guess the result comes from.
bvp::BvpSolution fixed_time_from_guesses(ocp::DifferentiableDynamics& dynamics,
                                         const ocp::TimeEnergyProblem& problem,
                                         const ContinuationOptions& options, double eps, double T,
                                         const bvp::CollocationOptions& collocation,
                                         const std::string& label,
                                         std::vector<ContinuationStep>& log, FixedTimeGuess& source,
                                         bool fine_mesh = true);

/// The fixed-time problem at (eps, T) solved from (mesh, y). A fuel term's dead zone makes
/// u* = 0 with du*/dsigma = 0 wherever the guess needs little control, and Newton's matrix
/// singular: the same problem without it comes first.
bvp::BvpSolution solve_fixed_time(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem, double eps, double T,
                                  std::vector<double> mesh, Eigen::MatrixXd y,
                                  const bvp::CollocationOptions& collocation);

/// The motion from the start over T under the constant control u0 that best holds the start
/// (least squares of f(x0, u0) = 0, clamped into the box), on options.initial_nodes equally
/// spaced nodes, with costates fitting u0: an arm at rest stays where it is, held against gravity;
/// a start that no control in the box holds drifts (an oscillator swings, an arm falls). Without
/// drift (u0 = 0, zero costates) it solves the fixed-time problem whose target is where it ends
/// exactly; holding against gravity, nearly. False when the motion is not finite.
bool holding_motion(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
                    const ContinuationOptions& options, double eps, double T,
                    bvp::BvpSolution& motion);

/// The fixed-time problem at (eps, T) from the solution in `nearby` (same eps) whose T is
/// nearest in ratio, then by moving the target from where the holding motion ends (each step a
/// fixed-time BVP; docs/derivations/pmp_time_energy.md): where the guesses of
/// fixed_time_from_guesses fail, at a higher cost. `source` says which one the result comes from.
bvp::BvpSolution fixed_time_from_nearby_or_moving_target(
    ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
    const ContinuationOptions& options, double eps, double T,
    const bvp::CollocationOptions& collocation, const std::string& label,
    const FixedTimeSolutions& nearby, std::vector<ContinuationStep>& log, FixedTimeGuess& source);

}  // namespace mintime::indirect::detail
