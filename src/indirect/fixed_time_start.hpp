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

/// The fixed-time problem at (eps, T) reached by moving its target: from where the motion under
/// the constant control that best holds the start (clamped into the box) ends at T (s = 0, which
/// that motion solves, at least nearly) straight to the problem's target (s = 1), each step a
/// fixed-time BVP from the secant through the last two solutions (HomotopySteps) on a
/// continuation step's node budget. Saturation and the nonlinearity of a long move come in a step
/// at a time, where Newton from a guess of the whole move diverges. Not converged when s = 1 is
/// not reached (max_iterations when max_steps ran out), then with the last target's solution
/// once one was reached.
/// Where a homotopy of fixed-time problems (a moving target, a stretch in T) stalled after two
/// accepted steps: the family it followed, with its parameter as the last unknown
/// (bvp::continue_by_arclength), and its last two solutions, p the parameter's value.
struct HomotopyStall {
  bvp::BvpProblem family;
  double target = 1.0;  ///< the parameter of the problem to solve (s = 1, or its T)
  double lowest = 0.0;  ///< below this the branch is given up
  bvp::BvpSolution before, now;
  std::string what;  ///< e.g. "the moving target's branch from s = 0.156"
};

/// `stall` (if given) gets where its steps in s stalled, for fixed_time_past_folds.
bvp::BvpSolution fixed_time_by_moving_target(ocp::DifferentiableDynamics& dynamics,
                                             const ocp::TimeEnergyProblem& problem,
                                             const ContinuationOptions& options, double eps,
                                             double T, const bvp::CollocationOptions& collocation,
                                             const std::string& label,
                                             std::vector<ContinuationStep>& log,
                                             std::optional<HomotopyStall>* stall = nullptr);

/// A stalled homotopy's branch of solutions followed in arclength instead
/// (bvp::continue_by_arclength: past folds, where the solutions turn back in the parameter, and
/// where they turn so steeply that its steps miss them) to its target, then the problem itself
/// solved from there at `collocation`. Not converged when the branch does not get there (with
/// the last solution along it, of another problem) or the problem fails from it. A branch past
/// a fold may end on another extremal than a direct route would: a last resort.
bvp::BvpSolution fixed_time_past_folds(ocp::DifferentiableDynamics& dynamics,
                                       const ocp::TimeEnergyProblem& problem,
                                       const ContinuationOptions& options, double eps, double T,
                                       const bvp::CollocationOptions& collocation,
                                       HomotopyStall stall, const std::string& label,
                                       std::vector<ContinuationStep>& log);

/// The fixed-time problem at (eps, T) reached through other final times: the guesses of
/// fixed_time_from_guesses at T/2, 2T, T/4, 4T, T/8, 8T until one converges (at `collocation`,
/// without a moving target), then T itself approached geometrically from there, T(s) =
/// T0^(1-s) T^s, each step a fixed-time BVP from the secant through the last two solutions
/// (HomotopySteps) on a continuation step's node budget; when a stretch stops, the next T0 of
/// that list whose guesses converge starts another. Where the motion over T strays far from
/// every guess (minimum energy over a long T under gravity swings the arm down and back) but not
/// over a shorter one, and where saturation over a short T stops Newton from the guesses but not
/// from the solution over a longer one. Not converged when no other T converged or T was not
/// reached from any, with why each stretch stopped (no solution: only the final T's would do).
/// `stalls` (if given) gets where each stretch stalled after two accepted steps, the family in T,
/// for fixed_time_past_folds.
bvp::BvpSolution fixed_time_by_stretching_time(ocp::DifferentiableDynamics& dynamics,
                                               const ocp::TimeEnergyProblem& problem,
                                               const ContinuationOptions& options, double eps,
                                               double T, const bvp::CollocationOptions& collocation,
                                               const std::string& label,
                                               std::vector<ContinuationStep>& log,
                                               std::vector<HomotopyStall>* stalls = nullptr);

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
