#pragma once

// The homotopies of fixed-time PMP problems that reach a fixed-time problem where its guesses
// fail: the target moved from where the holding motion ends, T stretched from another final time,
// and either followed in arclength past where its steps stalled
// (docs/derivations/pmp_time_energy.md).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mintime/bvp/collocation_solver.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::indirect::detail {

/// Where a homotopy of fixed-time problems (a moving target, a stretch in T) stalled, with a
/// solution before its last (the start, where it has rates, or an accepted step): the family it
/// followed, with its parameter as the last unknown (bvp::continue_by_arclength), and its last two
/// solutions, p the parameter's value.
struct HomotopyStall {
  bvp::BvpProblem family;
  double target = 1.0;  ///< the parameter of the problem to solve (s = 1, or its T)
  /// Outside [lowest, highest] the branch is given up.
  double lowest = 0.0;
  double highest = std::numeric_limits<double>::infinity();
  bool parameter_is_time = false;  ///< the parameter is T (the log's T of each attempt)
  bvp::BvpSolution before, now;
  std::string what;  ///< e.g. "the moving target's branch from s = 0.156"
};

/// The fixed-time problem at (eps, T) reached by moving its target: from where the motion under
/// the constant control that best holds the start (clamped into the box) ends at T (s = 0, which
/// that motion solves, at least nearly) straight to the problem's target (s = 1), each step a
/// fixed-time BVP from the secant through the last two solutions (HomotopySteps) on a
/// continuation step's node budget. Saturation and the nonlinearity of a long move come in a step
/// at a time, where Newton from a guess of the whole move diverges. Not converged when s = 1 is
/// not reached (max_iterations when max_steps ran out), then with the last target's solution
/// once one was reached.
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
/// a fold may end on another extremal than a direct route would: a last resort. On success
/// `summary` says how many solves it took and how often the parameter turned back (near a fold
/// the solutions on different meshes may also turn back and forth by their collocation error).
bvp::BvpSolution fixed_time_past_folds(ocp::DifferentiableDynamics& dynamics,
                                       const ocp::TimeEnergyProblem& problem,
                                       const ContinuationOptions& options, double eps, double T,
                                       const bvp::CollocationOptions& collocation,
                                       HomotopyStall stall, const std::string& label,
                                       std::vector<ContinuationStep>& log, std::string& summary);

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

}  // namespace mintime::indirect::detail
